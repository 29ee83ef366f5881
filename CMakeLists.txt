# SPDX-License-Identifier: GPL-2.0-only
#
# The intent-sharing contributed module: highway traffic (IDM + MOBIL), trajectory prediction,
# lane-change coordination triggers and the SAE J3186 MSCM protocol over 802.11p.
# Built by ns-3.37's CMake as contrib/intent-sharing.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The module object library does not inherit the include path of the Eigen3::Eigen target.
include_directories(${EIGEN3_INCLUDE_DIRS})

set(intent_sharing_sources
    model/road-geometry.cc
    model/idm-model.cc
    model/traffic-state.cc
    model/mobil-model.cc
    model/traffic-stepper.cc
    model/highway-traffic.cc
    model/highway-mobility-model.cc
    model/trajectory.cc
    model/predicted-scene.cc
    model/trajectory-predictor.cc
    model/constant-speed-predictor.cc
    model/kinematic-history.cc
    model/constant-acceleration-predictor.cc
    model/intent-predictor.cc
    model/lane-change-trigger.cc
    model/coordination-manager.cc
    model/coordination-controller.cc
    model/mscm-message.cc
    helper/highway-traffic-helper.cc
)

set(intent_sharing_headers
    model/no-vehicle.h
    model/road-geometry.h
    model/vehicle-params.h
    model/acceleration-profile.h
    model/idm-model.h
    model/traffic-state.h
    model/mobil-model.h
    model/traffic-stepper.h
    model/highway-traffic.h
    model/highway-mobility-model.h
    model/trajectory.h
    model/predicted-scene.h
    model/trajectory-predictor.h
    model/constant-speed-predictor.h
    model/kinematic-history.h
    model/constant-acceleration-predictor.h
    model/intent-predictor.h
    model/lane-change-trigger.h
    model/coordination-record.h
    model/coordination-transport.h
    model/coordination-manager.h
    model/coordination-controller.h
    model/mscm-message.h
    model/mscm-statistics.h
    helper/highway-traffic-helper.h
)

set(intent_sharing_test_sources
    test/road-geometry-test-suite.cc
    test/idm-model-test-suite.cc
    test/mobil-model-test-suite.cc
    test/traffic-stepper-test-suite.cc
    test/highway-traffic-test-suite.cc
    test/trajectory-test-suite.cc
    test/predictor-test-suite.cc
    test/trigger-test-suite.cc
    test/coordination-test-suite.cc
)

build_lib(
  LIBNAME intent-sharing
  SOURCE_FILES ${intent_sharing_sources}
  HEADER_FILES ${intent_sharing_headers}
  LIBRARIES_TO_LINK ${libwave}
                    ${libstats}
                    ${libmobility}
                    ${libcore}
                    Eigen3::Eigen
  TEST_SOURCES ${intent_sharing_test_sources}
)
