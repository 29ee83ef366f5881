/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/test.h"
#include "ns3/trajectory.h"

using namespace ns3;

/**
 * \ingroup intent-sharing-tests
 * \brief Interpolation, extrapolation and seam-aware gaps of trajectories.
 */
class TrajectoryTestCase : public TestCase
{
  public:
    TrajectoryTestCase()
        : TestCase("interpolation at any time and gaps across the seam")
    {
    }

  private:
    void DoRun() override
    {
        Trajectory tr;
        tr.Reset(7, 5.0, 10.0, 0.1);
        // 20 m/s braking at 2 m/s^2, lane change to 1 at the fourth point.
        for (int k = 0; k <= 50; ++k)
        {
            double t = 0.1 * k;
            tr.Append(100.0 + 20.0 * t - t * t, k >= 3 ? 1 : 0, 20.0 - 2.0 * t, -2.0);
        }
        NS_TEST_ASSERT_MSG_EQ(tr.GetN(), 51u, "points");
        NS_TEST_ASSERT_MSG_EQ_TOL(tr.GetEndTime(), 15.0, 1e-9, "end time");
        TrajectoryPoint p = tr.At(10.25);
        // Linear between the points at 10.2 s (103.96 m) and 10.3 s (105.91 m).
        NS_TEST_ASSERT_MSG_EQ_TOL(p.s, 0.5 * (103.96 + 105.91), 1e-9, "interpolated position");
        NS_TEST_ASSERT_MSG_EQ_TOL(p.v, 19.5, 1e-9, "interpolated speed");
        NS_TEST_ASSERT_MSG_EQ(p.lane, 0u, "lane of the earlier point");
        NS_TEST_ASSERT_MSG_EQ(tr.At(10.3).lane, 1u, "lane change at its point");
        NS_TEST_ASSERT_MSG_EQ_TOL(tr.At(10.3).s, 105.91, 1e-9, "exact at a point");
        // Outside the points: constant speed.
        NS_TEST_ASSERT_MSG_EQ_TOL(tr.At(9.0).s, 100.0 - 20.0, 1e-9, "before the start");
        NS_TEST_ASSERT_MSG_EQ_TOL(tr.At(16.0).s, 100.0 + 100.0 - 25.0 + 10.0, 1e-9, "after");

        // Gaps use the road: 4990 and 5010 (unwrapped) are 20 m apart, and so are 4990 and 10.
        RoadGeometry road(5000.0);
        Trajectory rear;
        Trajectory front;
        Trajectory wrapped;
        rear.Reset(1, 5.0, 0.0, 0.1);
        front.Reset(2, 5.0, 0.0, 0.1);
        wrapped.Reset(3, 5.0, 0.0, 0.1);
        for (int k = 0; k < 10; ++k)
        {
            rear.Append(4990.0 + 3.0 * 0.1 * k, 0, 30.0, 0.0);
            front.Append(5010.0 + 2.0 * 0.1 * k, 0, 20.0, 0.0);
            wrapped.Append(10.0 + 2.0 * 0.1 * k, 0, 20.0, 0.0);
        }
        NS_TEST_ASSERT_MSG_EQ_TOL(Trajectory::Gap(road, rear, front, 0.0), 15.0, 1e-9, "unwrapped");
        NS_TEST_ASSERT_MSG_EQ_TOL(Trajectory::Gap(road, rear, wrapped, 0.0), 15.0, 1e-9, "wrapped");
        NS_TEST_ASSERT_MSG_EQ_TOL(Trajectory::Gap(road, rear, wrapped, 0.5),
                                  15.0 - 0.5,
                                  1e-9,
                                  "closing across the seam");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Trajectory suite.
 */
class TrajectoryTestSuite : public TestSuite
{
  public:
    TrajectoryTestSuite()
        : TestSuite("intent-sharing-trajectory", UNIT)
    {
        AddTestCase(new TrajectoryTestCase, TestCase::QUICK);
    }
};

static TrajectoryTestSuite g_trajectoryTestSuite; //!< Static variable for registration
