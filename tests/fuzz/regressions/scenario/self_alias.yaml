a: &x [*x]
name: &n
  - *n
