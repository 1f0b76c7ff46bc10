# tests for rcmsim_install
