# tests for rcmsim_description
