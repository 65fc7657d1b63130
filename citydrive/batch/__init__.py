"""Cohorts of lessons: a batch's lessons expanded from its axes, each run in a fresh process
by an executor (a local process pool or a Ray cluster), their rows kept in
`OUT/results.sqlite` and summed up in `OUT/summary.html`."""
