# Robustness tests: concurrency, allocation failure, fuzz corpus replay.
