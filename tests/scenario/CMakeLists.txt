# tests for rcmsim_scenario
