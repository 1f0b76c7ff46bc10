# tests for rcmsim_sim
