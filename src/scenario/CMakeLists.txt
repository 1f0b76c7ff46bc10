# rcmsim_scenario: filled in by its issue
