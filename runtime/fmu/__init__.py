"""FMI 2.0 FMUs of generated models (``flexmex fmu``): modelDescription.xml (modeldesc),
the dependencies from the Jacobians' sparsity (sparsity), the build and the packaging (build).
The C is in runtime/csrc/fmi2/ (generic) and templates/fmu_model.c.j2 (per model)."""
from .build import build_fmu, summary  # noqa: F401
