# tests for rcmsim_render
