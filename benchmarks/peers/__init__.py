"""The peers of ``benchmarks/bench_peers.py``: the full model written with the tools a user
without drillsim would pick (one module each), plus what they share (``common``) and the
benchmark's driver (``driver``).  See ``benchmarks/README.md``."""
