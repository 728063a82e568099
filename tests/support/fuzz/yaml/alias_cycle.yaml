medium: &m
  concentration: *m
interaction: *m
<<: *m
