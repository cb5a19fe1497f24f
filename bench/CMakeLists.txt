# Benchmarks: added with the bare comparison program.
