# a csv path with a bad row
path:
  type: csv
  file: bad_row.csv
