# tests for rcmsim_run
