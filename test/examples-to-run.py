#! /usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)

# A list of C++ examples to run in order to ensure that they remain
# buildable and runnable over time.  Each tuple in the list contains
#
#     (example_name, do_run, do_valgrind_run).
#
# See test.py for more information.
cpp_examples = [
    ("highway-intent --length=3000 --duration=60 --warmup=30", "True", "False"),
    ("highway-intent --length=1000 --duration=10 --warmup=5 --channel=wave --predictor=intent-v2x", "True", "False"),
    ("highway-intent --length=1000 --duration=3 --warmup=2 --channel=wave --radio=stock", "True", "False"),
    ("highway-intent --length=2000 --duration=10 --warmup=5 --channel=wave --radio=abstract --predictor=intent-v2x", "True", "False"),
    ("highway-intent --length=1000 --duration=3 --warmup=2 --channel=wave --channelMetrics=false", "True", "False"),
    ("highway-intent --length=1000 --duration=3 --warmup=2 --channel=wave --rxSensitivity=-92 --floor=-95", "True", "False"),
    ("highway-intent --length=1000 --duration=3 --warmup=2 --channel=wave --propagation=winner-b1 --shadowing=3 --shadowingDistance=25", "True", "False"),
    ("highway-intent --duration=60 --warmup=30 --predictor=intent", "True", "False"),
    ("highway-intent --duration=60 --warmup=30 --predictor=baseline-ca --scenario=obstacle", "True", "False"),
    ("highway-intent --length=2000 --duration=10 --warmup=5 --channel=wave --radio=abstract --predictor=intent --penetration=0.5 --truckPenetration=0 --scenario=obstacle", "True", "False"),
    ("highway-intent --length=1000 --duration=5 --warmup=2 --channel=wave --radio=abstract --predictor=intent-v2x --intentPolicy=periodic --intentRate=5", "True", "False"),
    ("highway-intent --profile=study-text --length=1000 --duration=5 --warmup=2 --predictor=intent", "True", "False"),
    ("traffic-benchmark --seconds=10", "True", "False"),
    ("prediction-benchmark --seconds=5 --warmup=5", "True", "False"),
    ("prediction-error --warmup=10 --samples=2 --egoStride=50", "True", "False"),
    ("intent-v2x-benchmark --density=15 --seconds=6 --warmup=5 --sampleEvery=50", "True", "False"),
    ("radio-benchmark --density=2 --length=3000 --seconds=2 --channel=all --pdr=1", "True", "False"),
    ("radio-benchmark --density=2 --length=3000 --seconds=2 --channel=both --pdr=1 --propagation=winner-b1 --shadowing=3", "True", "False"),
    ("radio-benchmark --density=2 --length=3000 --seconds=1 --channel=highway --metrics=0", "True", "False"),
]

# A list of Python examples to run in order to ensure that they remain
# runnable over time.  Each tuple in the list contains
#
#     (example_name, do_run).
#
# See test.py for more information.
python_examples = []
