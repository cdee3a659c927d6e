# Benchmarks (Google Benchmark). Run: build/bin/bifurc_bench_pipeline
