# benchmarks: added with the core
