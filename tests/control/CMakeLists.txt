# tests for rcmsim_control
