/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/idm-model.h"
#include "ns3/test.h"
#include "ns3/traffic-state.h"
#include "ns3/traffic-stepper.h"

#include <algorithm>
#include <cmath>

using namespace ns3;

/**
 * \ingroup intent-sharing-tests
 * \brief IDM acceleration against hand-computed closed-form values.
 */
class IdmClosedFormTestCase : public TestCase
{
  public:
    IdmClosedFormTestCase()
        : TestCase("IDM acceleration equals the closed form")
    {
    }

  private:
    void DoRun() override
    {
        const double v0 = 120.0 / 3.6;
        // Approaching: s* = 2 + 30 + 20*2/(2 sqrt(1.5)) = 48.3299 m; 1 - 0.6^4 - (s*/30)^2.
        NS_TEST_ASSERT_MSG_EQ_TOL(IdmModel::DesiredGap(20, 2, 1.5, 1.0, 1.5, 2.0),
                                  48.329931618554525,
                                  1e-12,
                                  "desired gap");
        NS_TEST_ASSERT_MSG_EQ_TOL(IdmModel::Acceleration(20, 30, 2, v0, 1.5, 1.0, 1.5, 2.0),
                                  -1.7249136558379519,
                                  1e-12,
                                  "approaching a slower leader");
        // Opening gap: the dynamic part is negative and clipped, s* = s0.
        NS_TEST_ASSERT_MSG_EQ_TOL(IdmModel::Acceleration(10, 20, -5, v0, 1.5, 1.0, 1.5, 2.0),
                                  1.0 - 0.0081 - 0.01,
                                  1e-12,
                                  "opening gap");
        // Free road at the desired speed: zero; above it: braking.
        NS_TEST_ASSERT_MSG_EQ_TOL(IdmModel::FreeAcceleration(v0, v0, 1.0, 4.0), 0.0, 1e-12, "v0");
        NS_TEST_ASSERT_MSG_EQ((IdmModel::FreeAcceleration(1.1 * v0, v0, 1.0, 4.0) < 0.0),
                              true,
                              "above v0");
        // Equilibrium: s_e(25) = (2 + 37.5) / sqrt(1 - 0.75^4) and IDM gives 0 there.
        double se = IdmModel::EquilibriumGap(25, v0, 1.5, 2.0);
        NS_TEST_ASSERT_MSG_EQ_TOL(se, 47.774709388366325, 1e-9, "s_e(v)");
        NS_TEST_ASSERT_MSG_EQ_TOL(IdmModel::Acceleration(25, se, 0, v0, 1.5, 1.0, 1.5, 2.0),
                                  0.0,
                                  1e-12,
                                  "zero acceleration at equilibrium");
        NS_TEST_ASSERT_MSG_EQ_TOL(IdmModel::EquilibriumSpeed(se, v0, 1.5, 2.0),
                                  25.0,
                                  1e-9,
                                  "v_e inverts s_e");
        NS_TEST_ASSERT_MSG_EQ(IdmModel::EquilibriumSpeed(1.0, v0, 1.5, 2.0), 0.0, "below s0");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief A single-lane ring converges to the IDM steady state of its density.
 */
class IdmRingTestCase : public TestCase
{
  public:
    IdmRingTestCase()
        : TestCase("a single-lane ring converges to s_e(v)")
    {
    }

  private:
    void DoRun() override
    {
        const double L = 2000.0;
        const uint32_t n = 25;
        RoadGeometry road(L, 1, 3.5, 1, true, 0.0);
        VehicleParams car; // default car: v0 120 km/h, T 1.5 s, a 1, b 1.5, s0 2, 5 m
        TrafficState st(road);
        st.SetTypes({car});
        for (uint32_t k = 0; k < n; ++k)
        {
            TrafficState::VehicleInit init;
            init.id = k;
            init.desiredSpeed = car.desiredSpeed;
            // Unequal gaps and speeds: the model has to even them out.
            init.position = k * L / n + (k % 2 ? 12.0 : -12.0);
            init.speed = 15.0 + (k % 3);
            st.Add(init);
        }
        st.SortLanes();
        TrafficStepper stepper;
        for (int k = 0; k < 6000; ++k)
        {
            stepper.Step(st);
        }
        const double gap = L / n - car.length;
        const double ve = IdmModel::EquilibriumSpeed(gap, car.desiredSpeed, car.timeGap, 2.0);
        for (uint32_t i = 0; i < n; ++i)
        {
            NS_TEST_ASSERT_MSG_EQ_TOL(st.GetSpeed(i), ve, 0.01, "speed of vehicle " << i);
            NS_TEST_ASSERT_MSG_EQ_TOL(st.Gap(i, st.Leader(i)),
                                      IdmModel::EquilibriumGap(st.GetSpeed(i),
                                                               car.desiredSpeed,
                                                               car.timeGap,
                                                               car.minimumGap),
                                      0.05,
                                      "gap of vehicle " << i);
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief One IDM: the stepper's vectorised (Eigen) evaluation equals the scalar formula that
 * MOBIL and the trigger use, keep-right rule included.
 */
class IdmVectorScalarTestCase : public TestCase
{
  public:
    IdmVectorScalarTestCase()
        : TestCase("scalar and vectorised IDM (and keep-right rule) agree to 1e-12")
    {
    }

  private:
    void DoRun() override
    {
        RoadGeometry road(2000.0, 3, 3.5, 1, true, 0.0);
        TrafficState st(road);
        VehicleParams car;
        VehicleParams truck = car;
        truck.vehicleClass = VehicleParams::TRUCK;
        truck.length = 12.0;
        truck.timeGap = 1.7;
        truck.maxAcceleration = 0.4;
        st.SetTypes({car, truck});
        // Unequal gaps, speeds above and below the critical speed, cars and trucks.
        for (uint32_t l = 0; l < 3; ++l)
        {
            for (uint32_t k = 0; k < 20; ++k)
            {
                TrafficState::VehicleInit init;
                init.id = st.GetN();
                init.type = (k % 5 == 2 && l < 2) ? 1 : 0;
                init.lane = l;
                init.position = k * 100.0 + (k * 37 + l * 11) % 50;
                init.speed = 8.0 + (k * 7 + l * 3) % 28;
                init.desiredSpeed = 22.0 + (k * 5 + l) % 16;
                st.Add(init);
            }
        }
        st.SortLanes();
        TrafficStepper stepper;
        uint32_t keepRight = 0;
        double worst = 0.0;
        for (int step = 0; step < 20; ++step)
        {
            TrafficState before = st;
            stepper.Step(st);
            for (uint32_t i = 0; i < st.GetN(); ++i)
            {
                const uint32_t lead = before.Leader(i);
                const double scalar = stepper.Acceleration(before,
                                                           i,
                                                           before.GetGlobalLane(i),
                                                           lead,
                                                           TrafficState::NONE);
                worst = std::max(worst, std::abs(scalar - st.GetAcceleration(i)));
                keepRight += std::abs(scalar - stepper.IdmAcceleration(before, i, lead)) > 1e-9;
            }
        }
        NS_TEST_ASSERT_MSG_LT_OR_EQ(worst, 1e-12, "largest difference");
        NS_TEST_ASSERT_MSG_GT(keepRight, 20u, "the keep-right rule acted in the comparison");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief IDM suite.
 */
class IdmModelTestSuite : public TestSuite
{
  public:
    IdmModelTestSuite()
        : TestSuite("intent-sharing-idm", UNIT)
    {
        AddTestCase(new IdmClosedFormTestCase, TestCase::QUICK);
        AddTestCase(new IdmRingTestCase, TestCase::QUICK);
        AddTestCase(new IdmVectorScalarTestCase, TestCase::QUICK);
    }
};

static IdmModelTestSuite g_idmModelTestSuite; //!< Static variable for registration
