"""Monte Carlo campaigns and gain sweeps on Dask: ``flexmex sweep STUDY.toml``.

* :mod:`.study`    -- the study file: parsing and validation (one-line errors, exit 2)
* :mod:`.sampling` -- the draws of one sample (SeedSequence((seed, replicate)))
* :mod:`.worker`   -- worker-side execution: rule checks, one C-driver call per sample, metrics
* :mod:`.store`    -- the Parquet results store (one part per finished batch; resume)
* :mod:`.summary`  -- percentiles, failures, worst cases with replay commands, ranking, plots
* :mod:`.campaign` -- the Dask orchestration (embedded LocalCluster or --scheduler) and progress
"""
