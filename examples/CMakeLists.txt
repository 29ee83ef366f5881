# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
build_lib_example(
  NAME highway-intent
  SOURCE_FILES highway-intent.cc
               highway-intent-parameters.cc
               highway-intent-scenario.cc
               highway-intent-results.cc
               highway-intent-profile.cc
  LIBRARIES_TO_LINK ${libintent-sharing}
                    ${libcore}
)

build_lib_example(
  NAME traffic-benchmark
  SOURCE_FILES traffic-benchmark.cc
  LIBRARIES_TO_LINK ${libintent-sharing}
                    ${libcore}
)

build_lib_example(
  NAME prediction-benchmark
  SOURCE_FILES prediction-benchmark.cc
  LIBRARIES_TO_LINK ${libintent-sharing}
                    ${libcore}
)

build_lib_example(
  NAME prediction-error
  SOURCE_FILES prediction-error.cc
  LIBRARIES_TO_LINK ${libintent-sharing}
                    ${libcore}
)

build_lib_example(
  NAME radio-benchmark
  SOURCE_FILES radio-benchmark.cc
  LIBRARIES_TO_LINK ${libintent-sharing}
                    ${libwave}
                    ${libwifi}
                    ${libnetwork}
                    ${libmobility}
                    ${libcore}
)

build_lib_example(
  NAME intent-v2x-benchmark
  SOURCE_FILES intent-v2x-benchmark.cc
  LIBRARIES_TO_LINK ${libintent-sharing}
                    ${libcore}
)
