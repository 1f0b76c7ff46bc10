# tests for rcmsim_app (command line)
