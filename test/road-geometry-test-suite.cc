/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/road-geometry.h"
#include "ns3/test.h"

using namespace ns3;

/**
 * \ingroup intent-sharing-tests
 * \brief Seam arithmetic and Cartesian mapping of the periodic road.
 */
class RoadGeometrySeamTestCase : public TestCase
{
  public:
    RoadGeometrySeamTestCase()
        : TestCase("minimum-image distances and wrapping across the seam")
    {
    }

  private:
    void DoRun() override
    {
        RoadGeometry road(5000.0, 3, 3.5, 2, true, 3.0);
        NS_TEST_ASSERT_MSG_EQ_TOL(road.Wrap(5010.0), 10.0, 1e-9, "wrap above L");
        NS_TEST_ASSERT_MSG_EQ_TOL(road.Wrap(-10.0), 4990.0, 1e-9, "wrap below 0");
        NS_TEST_ASSERT_MSG_EQ((road.Wrap(-1e-18) < road.GetLength()), true, "never returns L");
        // 20 m apart across the seam is 20 m, not 4980 m.
        NS_TEST_ASSERT_MSG_EQ_TOL(road.Ahead(4990.0, 10.0), 20.0, 1e-9, "leader across seam");
        NS_TEST_ASSERT_MSG_EQ_TOL(road.Signed(4990.0, 10.0), 20.0, 1e-9, "signed across seam");
        NS_TEST_ASSERT_MSG_EQ_TOL(road.Signed(10.0, 4990.0), -20.0, 1e-9, "signed backwards");
        NS_TEST_ASSERT_MSG_EQ_TOL(road.Signed(0.0, 2600.0), -2400.0, 1e-9, "minimum image");

        RoadGeometry open(5000.0, 3, 3.5, 2, false, 3.0);
        NS_TEST_ASSERT_MSG_EQ_TOL(open.Ahead(4990.0, 10.0), -4980.0, 1e-9, "open road");

        // Direction 1 runs towards -x; lane 0 is the outermost on both sides of the median.
        NS_TEST_ASSERT_MSG_EQ_TOL(road.X(1, 100.0), 4900.0, 1e-9, "x of direction 1");
        NS_TEST_ASSERT_MSG_EQ_TOL(road.Y(0, 0), -(1.5 + 2.5 * 3.5), 1e-9, "y of lane 0, dir 0");
        NS_TEST_ASSERT_MSG_EQ_TOL(road.Y(0, 2), -(1.5 + 0.5 * 3.5), 1e-9, "y of lane 2, dir 0");
        NS_TEST_ASSERT_MSG_EQ_TOL(road.Y(1, 0), 1.5 + 2.5 * 3.5, 1e-9, "y of lane 0, dir 1");
        NS_TEST_ASSERT_MSG_EQ(road.GlobalLane(1, 2), 5u, "global lane");

        NS_TEST_ASSERT_MSG_EQ(RoadGeometry::Check(-1.0, 3, 3.5, 2, 3.0).empty(),
                              false,
                              "a negative length is refused");
        NS_TEST_ASSERT_MSG_EQ(RoadGeometry::Check(5000.0, 3, 3.5, 3, 3.0).empty(),
                              false,
                              "three directions are refused");
        NS_TEST_ASSERT_MSG_EQ(RoadGeometry::Check(5000.0, 3, 3.5, 2, 3.0),
                              std::string(),
                              "the study's road is valid");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Road geometry suite.
 */
class RoadGeometryTestSuite : public TestSuite
{
  public:
    RoadGeometryTestSuite()
        : TestSuite("intent-sharing-road", UNIT)
    {
        AddTestCase(new RoadGeometrySeamTestCase, TestCase::QUICK);
    }
};

static RoadGeometryTestSuite g_roadGeometryTestSuite; //!< Static variable for registration
