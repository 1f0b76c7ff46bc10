# rcmsim_run: filled in by its issue
