"""The reproduction of the seed's examples (K. A. Ford, AFIT 1997, Chapters 5-6): the named
scenarios with their cited numbers and the seed's statements about them
(:mod:`.scenarios`), and ``REPORT.md`` (:mod:`.report`).  It sits on the general runtime
(:mod:`flexmex.runtime.runs`, :mod:`flexmex.runtime.sim`, :mod:`flexmex.runtime.model`), which never imports it."""
