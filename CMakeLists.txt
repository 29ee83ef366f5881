# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
#
# The intent-sharing contributed module: highway traffic (IDM + MOBIL), trajectory prediction,
# lane-change coordination triggers and the SAE J3186 MSCM protocol over 802.11p.
# Built by ns-3.37's CMake as contrib/intent-sharing.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The module object library does not inherit the include path of the Eigen3::Eigen target.
# A system include: Eigen's own headers warn under -O3 -march=native (AVX-512 paths), which
# would fail the optimized build with INTENT_SHARING_WERROR; the module's files still warn.
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS})
# Outcomes are written with SQLite's C API (libsqlite3-dev; utils/bootstrap.sh installs it).
find_package(SQLite3 REQUIRED)
include_directories(${SQLite3_INCLUDE_DIRS})

# Warnings in the module's own files fail its build when INTENT_SHARING_WERROR is on, with the
# flags ns-3's --enable-werror adds to all of ns-3 (-Werror, deprecations still warnings only);
# set for this directory (library, tests, examples), so ns-3's own sources keep their flags.
# The CI turns it on (INTENT_SHARING_WERROR=1 utils/bootstrap.sh); a fresh build is warning-free.
option(INTENT_SHARING_WERROR "Treat compiler warnings in the intent-sharing module as errors" OFF)
if(INTENT_SHARING_WERROR)
  add_compile_options(-Werror -Wno-error=deprecated-declarations)
  # With -march=native (the optimized profile) GCC 12 reports a false "(may be) used
  # uninitialized" inside its own avx512fintrin.h where Eigen's AVX-512 code is inlined into
  # ours (GCC bug 105593; "is used" once instrumented for profiling): a warning there, not an
  # error. The default profile, which the CI's tests build, still fails on any such warning in
  # the module's code.
  if(NS3_NATIVE_OPTIMIZATIONS)
    add_compile_options(-Wno-error=maybe-uninitialized -Wno-error=uninitialized)
  endif()
endif()

# Profile-guided and link-time optimisation of the module's own code (utils/pgo-build.sh drives
# both; off by default; ns-3's own libraries are never affected). INTENT_SHARING_PGO=generate
# instruments the module, its training runs write their profiles into INTENT_SHARING_PGO_DIR,
# and =use compiles it again with them (a source changed since keeps the ordinary optimisation
# of its changed functions: a stale profile warns, it does not fail the build).
# INTENT_SHARING_LTO optimises the module's library and programs across its files at link time;
# GCC's LTO objects need GCC's linker plugin, which lld (ns-3's default linker) lacks, so those
# targets link with ld.bfd.
set(INTENT_SHARING_PGO "" CACHE STRING "Profile-guided optimisation of the module: empty, generate or use")
set(INTENT_SHARING_PGO_DIR "${CMAKE_BINARY_DIR}/intent-sharing-pgo"
    CACHE PATH "Directory of the profiles of INTENT_SHARING_PGO")
option(INTENT_SHARING_LTO "Link-time optimisation of the intent-sharing module" OFF)
if(INTENT_SHARING_PGO STREQUAL "generate")
  add_compile_options(-fprofile-generate -fprofile-update=single
                      -fprofile-dir=${INTENT_SHARING_PGO_DIR})
  add_link_options(-fprofile-generate)
elseif(INTENT_SHARING_PGO STREQUAL "use")
  add_compile_options(-fprofile-use -fprofile-dir=${INTENT_SHARING_PGO_DIR}
                      -fprofile-partial-training -Wno-missing-profile
                      -Wno-error=coverage-mismatch)
elseif(NOT INTENT_SHARING_PGO STREQUAL "")
  message(FATAL_ERROR "INTENT_SHARING_PGO must be empty, generate or use, not '${INTENT_SHARING_PGO}'")
endif()
if(INTENT_SHARING_LTO)
  add_compile_options(-flto=auto -fno-semantic-interposition)
  add_link_options(-flto=auto -fno-semantic-interposition -fuse-ld=bfd)
endif()

# Recorded with every run (runs.module_version, runs.ns3_version).
set(INTENT_SHARING_VERSION 0.1)
add_definitions(-DINTENT_SHARING_VERSION="${INTENT_SHARING_VERSION}"
                -DINTENT_SHARING_NS3_VERSION="${NS3_VER}")

set(intent_sharing_sources
    model/traffic/road-geometry.cc
    model/traffic/idm-model.cc
    model/traffic/traffic-state.cc
    model/traffic/mobil-model.cc
    model/traffic/traffic-stepper.cc
    model/traffic/highway-traffic.cc
    model/traffic/highway-mobility-model.cc
    model/prediction/trajectory.cc
    model/prediction/predicted-scene.cc
    model/prediction/trajectory-predictor.cc
    model/prediction/constant-speed-predictor.cc
    model/prediction/kinematic-history.cc
    model/prediction/constant-acceleration-predictor.cc
    model/prediction/intent-predictor.cc
    model/prediction/received-intent.cc
    model/prediction/intent-store.cc
    model/prediction/intent-v2x-predictor.cc
    model/prediction/predictor-set.cc
    model/coordination/lane-change-trigger.cc
    model/coordination/trigger-check.cc
    model/coordination/mscm-agent.cc
    model/coordination/coordination-controller.cc
    model/coordination/mscm-fleet.cc
    model/messages/mscm-message.cc
    model/messages/mscm-statistics.cc
    model/coordination/mscm-application.cc
    model/messages/ideal-mscm-channel.cc
    model/messages/mscm-decoder.cc
    model/messages/mscm-transport.cc
    model/messages/ideal-mscm-transport.cc
    model/messages/net-device-mscm-transport.cc
    model/coordination/vehicle-perception.cc
    model/messages/mscm-codec.cc
    model/messages/mscm-header.cc
    helper/highway-traffic-helper.cc
    helper/mscm-helper.cc
    model/radio/periodic-image-mobility-model.cc
    model/radio/periodic-propagation-loss-model.cc
    model/radio/winner-b1-propagation-loss-model.cc
    model/radio/log-normal-shadowing-loss-model.cc
    model/radio/periodic-propagation-delay-model.cc
    model/radio/highway-wifi-channel.cc
    model/radio/highway-wifi-phy.cc
    helper/highway-wifi-phy-helper.cc
    helper/highway-wifi-helper.cc
    model/radio/medium-busy-intervals.cc
    model/radio/dcf-backoff.cc
    model/radio/abstract-wifi-parameters.cc
    model/radio/periodic-road-index.cc
    model/radio/abstract-wifi-channel.cc
    model/radio/abstract-wifi-net-device.cc
    model/outputs/abstract-channel-metrics-probe.cc
    model/outputs/outcome-database.cc
    model/outputs/log-histogram.cc
    model/outputs/fleet-statistics.cc
    model/outputs/channel-metrics.cc
    model/outputs/stack-channel-metrics-probe.cc
    helper/run-parameters.cc
)

set(intent_sharing_headers
    model/traffic/no-vehicle.h
    model/traffic/road-geometry.h
    model/traffic/vehicle-params.h
    model/traffic/acceleration-profile.h
    model/traffic/aligned-allocator.h
    model/traffic/idm-model.h
    model/traffic/traffic-state.h
    model/traffic/mobil-model.h
    model/traffic/traffic-stepper.h
    model/traffic/highway-traffic.h
    model/traffic/highway-mobility-model.h
    model/prediction/trajectory.h
    model/prediction/predicted-scene.h
    model/prediction/trajectory-predictor.h
    model/prediction/constant-speed-predictor.h
    model/prediction/kinematic-history.h
    model/prediction/constant-acceleration-predictor.h
    model/prediction/intent-predictor.h
    model/prediction/received-intent.h
    model/prediction/intent-store.h
    model/prediction/intent-v2x-predictor.h
    model/prediction/predictor-set.h
    model/coordination/lane-change-trigger.h
    model/coordination/coordination-record.h
    model/coordination/shadow-counters.h
    model/coordination/trigger-check.h
    model/coordination/mscm-agent.h
    model/coordination/coordination-controller.h
    model/coordination/mscm-fleet.h
    model/messages/mscm-message.h
    model/messages/mscm-codec.h
    model/messages/mscm-header.h
    model/messages/mscm-statistics.h
    model/coordination/mscm-application.h
    model/messages/ideal-mscm-channel.h
    model/messages/mscm-decoder.h
    model/messages/mscm-transport.h
    model/messages/ideal-mscm-transport.h
    model/messages/net-device-mscm-transport.h
    model/coordination/vehicle-perception.h
    helper/highway-traffic-helper.h
    helper/mscm-helper.h
    model/radio/periodic-image-mobility-model.h
    model/radio/periodic-propagation-loss-model.h
    model/radio/winner-b1-propagation-loss-model.h
    model/radio/log-normal-shadowing-loss-model.h
    model/radio/periodic-propagation-delay-model.h
    model/radio/highway-wifi-channel.h
    model/radio/highway-wifi-phy.h
    helper/highway-wifi-phy-helper.h
    helper/highway-wifi-helper.h
    model/radio/medium-busy-intervals.h
    model/radio/dcf-backoff.h
    model/radio/abstract-wifi-parameters.h
    model/radio/periodic-road-index.h
    model/radio/abstract-wifi-channel.h
    model/radio/abstract-wifi-net-device.h
    model/outputs/abstract-channel-metrics-probe.h
    model/outputs/outcome-database.h
    model/outputs/log-histogram.h
    model/outputs/fleet-statistics.h
    model/outputs/channel-metrics.h
    model/outputs/stack-channel-metrics-probe.h
    helper/run-parameters.h
)

set(intent_sharing_test_sources
    test/road-geometry-test-suite.cc
    test/idm-model-test-suite.cc
    test/mobil-model-test-suite.cc
    test/traffic-stepper-test-suite.cc
    test/highway-traffic-test-suite.cc
    test/trajectory-test-suite.cc
    test/predictor-test-suite.cc
    test/intent-v2x-test-suite.cc
    test/trigger-test-suite.cc
    test/coordination-test-suite.cc
    test/mscm-agent-test-suite.cc
    test/mscm-protocol-test-suite.cc
    test/channel-comparison-test-suite.cc
    test/mscm-codec-checks.cc
    test/mscm-header-test-suite.cc
    test/radio-test-suite.cc
    test/abstract-radio-test-suite.cc
    test/propagation-test-suite.cc
    test/outcome-database-test-suite.cc
    test/channel-metrics-test-suite.cc
    test/penetration-test-suite.cc
    test/perception-test-suite.cc
    test/shadow-predictor-test-suite.cc
)

build_lib(
  LIBNAME intent-sharing
  SOURCE_FILES ${intent_sharing_sources}
  HEADER_FILES ${intent_sharing_headers}
  LIBRARIES_TO_LINK ${libwave}
                    ${libwifi}
                    ${libpropagation}
                    ${libnetwork}
                    ${libstats}
                    ${libmobility}
                    ${libcore}
                    Eigen3::Eigen
                    SQLite::SQLite3
  TEST_SOURCES ${intent_sharing_test_sources}
)
