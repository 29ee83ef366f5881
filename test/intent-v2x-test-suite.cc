/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/constant-speed-predictor.h"
#include "ns3/double.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/intent-predictor.h"
#include "ns3/intent-store.h"
#include "ns3/intent-v2x-predictor.h"
#include "ns3/received-intent.h"
#include "ns3/rng-seed-manager.h"
#include "ns3/test.h"
#include "ns3/uinteger.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <random>

using namespace ns3;

namespace
{

/// The type table of these tests: a car, a slower truck (right and middle lanes), an obstacle.
std::vector<VehicleParams>
Types()
{
    VehicleParams car;
    VehicleParams truck;
    truck.vehicleClass = VehicleParams::TRUCK;
    truck.length = 12.0;
    truck.desiredSpeed = 80.0 / 3.6;
    truck.maxAcceleration = 0.6;
    truck.highestLane = 1;
    VehicleParams obstacle = car;
    obstacle.vehicleClass = VehicleParams::OBSTACLE;
    obstacle.highestLane = 0;
    return {car, truck, obstacle};
}

/// A one-direction road (three lanes by default).
TrafficState
MakeWorld(bool periodic, double length = 5000.0, uint32_t lanes = 3)
{
    TrafficState st(RoadGeometry(length, lanes, 3.5, 1, periodic, 0.0));
    st.SetTypes(Types());
    return st;
}

/// Adds a vehicle (v0 < 0: its class's default) and re-sorts the lanes.
uint32_t
AddVehicle(TrafficState& st, uint32_t lane, double s, double v, double v0 = -1.0, uint32_t type = 0)
{
    TrafficState::VehicleInit init;
    init.id = st.GetN();
    init.type = type;
    init.lane = lane;
    init.position = s;
    init.speed = v;
    init.desiredSpeed = v0 < 0.0 ? st.GetTypes()[type].desiredSpeed : v0;
    uint32_t i = st.Add(init);
    st.SortLanes();
    return i;
}

/// An Intent message of vehicle `sender` with the given points.
MscmMessage
MakeIntent(uint32_t sender,
           double timestamp,
           double length,
           const std::vector<MscmTrajectoryPoint>& points)
{
    MscmMessage m;
    m.type = MscmMessage::INTENT;
    m.source = sender;
    m.timestamp = timestamp;
    m.state.length = length;
    if (!points.empty())
    {
        m.state.lane = points.front().lane;
        m.state.position = points.front().s;
        m.state.speed = points.front().v;
    }
    m.trajectory = points;
    return m;
}

/// Points of constant acceleration a from (t0, s0, v0) every h, n points, in one lane.
std::vector<MscmTrajectoryPoint>
ConstantAcceleration(double t0, double s0, double v0, double a, double h, uint32_t n, uint8_t lane)
{
    std::vector<MscmTrajectoryPoint> pts;
    for (uint32_t k = 0; k < n; ++k)
    {
        double tau = k * h;
        pts.push_back({t0 + tau, s0 + v0 * tau + 0.5 * a * tau * tau, lane, v0 + a * tau});
    }
    return pts;
}

/// \return the scene trajectory of vehicle id, or nullptr
const Trajectory*
Find(const PredictedScene& scene, uint32_t id)
{
    uint32_t k = scene.Find(id);
    return k == 0xffffffffu ? nullptr : &scene.GetTrajectory(k);
}

/**
 * Fills a store with every vehicle's exact future (the world stepped on a copy), one point
 * every `every` steps over `seconds`: the Intents a perfect, lossless channel would deliver
 * if every vehicle planned perfectly.
 */
void
ExactFutureIntents(const TrafficState& world,
                   const TrafficStepper& stepper,
                   double seconds,
                   uint32_t every,
                   IntentStore& store)
{
    const auto steps = static_cast<uint32_t>(std::lround(seconds / stepper.GetConfig().timeStep));
    std::vector<std::vector<MscmTrajectoryPoint>> points(world.GetN());
    std::vector<double> unwrap(world.GetN(), 0.0);
    TrafficState future = world;
    TrafficStepper copy(stepper.GetConfig());
    auto record = [&]() {
        for (uint32_t i = 0; i < future.GetN(); ++i)
        {
            auto& p = points[future.GetId(i)];
            double s = future.GetPosition(i) + unwrap[i];
            if (!p.empty() && s < p.back().s - 0.5 * future.GetRoad().GetLength())
            {
                unwrap[i] += future.GetRoad().GetLength();
                s += future.GetRoad().GetLength();
            }
            p.push_back(
                {future.GetTime(), s, static_cast<uint8_t>(future.GetLane(i)), future.GetSpeed(i)});
        }
    };
    record();
    for (uint32_t k = 1; k <= steps; ++k)
    {
        copy.Step(future);
        if (k % every == 0)
        {
            record();
        }
    }
    for (uint32_t i = 0; i < world.GetN(); ++i)
    {
        auto in = ReceivedIntent::Create(
            MakeIntent(world.GetId(i), world.GetTime(), world.GetLength(i), points[world.GetId(i)]),
            world.GetRoad(),
            world.GetTypes());
        store.Add(in, world.GetTime());
    }
}

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief A received Intent: Hermite alignment, extrapolation, lanes, seam, validation, class.
 */
class ReceivedIntentTestCase : public TestCase
{
  public:
    ReceivedIntentTestCase()
        : TestCase("received intent: Hermite exact for constant acceleration, constant speed "
                   "past the end, lanes, seam, malformed rejected, class from length")
    {
    }

  private:
    void DoRun() override
    {
        RoadGeometry road(5000.0, 3, 3.5, 1, true, 0.0);
        const std::vector<VehicleParams> types = Types();
        // Braking at 1.5 m/s^2 from 30 m/s, a point every 0.5 s for 5 s.
        const double a = -1.5;
        auto pts = ConstantAcceleration(10.0, 1000.0, 30.0, a, 0.5, 11, 1);
        for (uint32_t k = 6; k < pts.size(); ++k)
        {
            pts[k].lane = 2; // a lane change announced at t = 13 s
        }
        auto in = ReceivedIntent::Create(MakeIntent(7, 10.0, 5.0, pts), road, types);
        NS_TEST_ASSERT_MSG_NE(in, nullptr, "a valid Intent");
        if (!in)
        {
            return;
        }
        NS_TEST_ASSERT_MSG_EQ(in->GetSender(), 7u, "sender");
        NS_TEST_ASSERT_MSG_EQ(in->GetN(), 11u, "no state point added: it is the first point");
        for (double t : {10.0, 10.17, 11.3, 12.49, 12.5, 13.01, 14.77, 15.0})
        {
            double s;
            double v;
            uint32_t lane;
            double acc = in->At(t, s, v, lane);
            double tau = t - 10.0;
            NS_TEST_ASSERT_MSG_EQ_TOL(s,
                                      1000.0 + 30.0 * tau + 0.5 * a * tau * tau,
                                      1e-9,
                                      "s " << t);
            NS_TEST_ASSERT_MSG_EQ_TOL(v, 30.0 + a * tau, 1e-9, "v " << t);
            if (t < 15.0)
            {
                NS_TEST_ASSERT_MSG_EQ_TOL(acc, a, 1e-9, "a " << t);
            }
            NS_TEST_ASSERT_MSG_EQ(lane,
                                  (t < 13.0 ? 1u : 2u),
                                  "lane of the point at or before " << t);
        }
        // Past the last point: constant speed, last lane; before the first: back at its speed.
        double s;
        double v;
        uint32_t lane;
        in->At(17.0, s, v, lane);
        const double s5 = 1000.0 + 30.0 * 5.0 + 0.5 * a * 25.0;
        const double v5 = 30.0 + a * 5.0;
        NS_TEST_ASSERT_MSG_EQ_TOL(s, s5 + 2.0 * v5, 1e-9, "constant speed past the end");
        NS_TEST_ASSERT_MSG_EQ_TOL(v, v5, 1e-12, "speed kept");
        NS_TEST_ASSERT_MSG_EQ(lane, 2u, "last lane kept");
        in->At(9.5, s, v, lane);
        NS_TEST_ASSERT_MSG_EQ_TOL(s, 1000.0 - 15.0, 1e-9, "extrapolated back at its speed");

        // Across the seam, wrapped by the sender: continuous, and Wrap puts it on the road.
        auto seam = ConstantAcceleration(0.0, 4990.0, 20.0, 0.0, 0.5, 5, 0);
        for (auto& p : seam)
        {
            p.s = road.Wrap(p.s);
        }
        auto ws = ReceivedIntent::Create(MakeIntent(1, 0.0, 5.0, seam), road, types);
        NS_TEST_ASSERT_MSG_NE(ws, nullptr, "valid");
        if (ws)
        {
            ws->At(1.25, s, v, lane);
            NS_TEST_ASSERT_MSG_EQ_TOL(s, 4990.0 + 25.0, 1e-9, "unwrapped across the seam");
            NS_TEST_ASSERT_MSG_EQ_TOL(road.Wrap(s), 15.0, 1e-9, "and wrapped onto the road");
        }

        // The current state is put in front when the trajectory starts later.
        auto late = ConstantAcceleration(1.0, 120.0, 20.0, 0.0, 0.5, 3, 0);
        MscmMessage m = MakeIntent(2, 0.0, 12.0, late);
        m.state.position = 100.0;
        auto li = ReceivedIntent::Create(m, road, types);
        NS_TEST_ASSERT_MSG_EQ((li ? li->GetN() : 0u), 4u, "state point prepended");
        NS_TEST_ASSERT_MSG_EQ((li ? li->GetType() : 9u), 1u, "12 m long: a truck");
        li = ReceivedIntent::Create(MakeIntent(2, 0.0, 5.3, late), road, types);
        NS_TEST_ASSERT_MSG_EQ((li ? li->GetType() : 9u), 0u, "5.3 m long: a car, not an obstacle");

        // The tracking rule's comparison of a new plan with the last Intent sent.
        double maxDs;
        double maxDv;
        NS_TEST_ASSERT_MSG_EQ(in->Compare(pts, road, maxDs, maxDv), false, "same lanes");
        NS_TEST_ASSERT_MSG_EQ_TOL(maxDs, 0.0, 1e-9, "same plan: no position difference");
        NS_TEST_ASSERT_MSG_EQ_TOL(maxDv, 0.0, 1e-9, "same plan: no speed difference");
        auto moved = pts;
        moved[4].s += 4.5;
        moved[7].v -= 0.6;
        moved[9].lane = 1;
        NS_TEST_ASSERT_MSG_EQ(in->Compare(moved, road, maxDs, maxDv), true, "a lane differs");
        NS_TEST_ASSERT_MSG_EQ_TOL(maxDs, 4.5, 1e-9, "the largest position difference");
        NS_TEST_ASSERT_MSG_EQ_TOL(maxDv, 0.6, 1e-9, "the largest speed difference");

        // Malformed contents are rejected, never queried.
        MscmMessage bad = MakeIntent(3, 0.0, 5.0, late);
        bad.type = MscmMessage::REQUEST;
        NS_TEST_ASSERT_MSG_EQ(ReceivedIntent::Create(bad, road, types), nullptr, "not an Intent");
        bad = MakeIntent(3, 0.0, 5.0, late);
        bad.trajectory[1].lane = 3;
        NS_TEST_ASSERT_MSG_EQ(ReceivedIntent::Create(bad, road, types), nullptr, "lane");
        bad = MakeIntent(3, 0.0, 5.0, late);
        bad.trajectory[2].t = bad.trajectory[1].t;
        NS_TEST_ASSERT_MSG_EQ(ReceivedIntent::Create(bad, road, types), nullptr, "time order");
        bad = MakeIntent(3, 0.0, 5.0, late);
        bad.trajectory[1].s = std::numeric_limits<double>::quiet_NaN();
        NS_TEST_ASSERT_MSG_EQ(ReceivedIntent::Create(bad, road, types), nullptr, "NaN");
        bad = MakeIntent(3, 0.0, 5.0, late);
        bad.trajectory[1].v = -1.0;
        NS_TEST_ASSERT_MSG_EQ(ReceivedIntent::Create(bad, road, types), nullptr, "speed < 0");
        bad = MakeIntent(3, 0.0, 5.0, late);
        bad.state.direction = 1;
        NS_TEST_ASSERT_MSG_EQ(ReceivedIntent::Create(bad, road, types), nullptr, "direction");
        bad = MakeIntent(3, 0.0, 5.0, {});
        auto only = ReceivedIntent::Create(bad, road, types);
        NS_TEST_ASSERT_MSG_EQ((only ? only->GetN() : 0u), 1u, "no points: the state alone");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The grid table of a received Intent returns what the cubic gives, bit for bit.
 */
class ReceivedIntentGridTestCase : public TestCase
{
  public:
    ReceivedIntentGridTestCase()
        : TestCase("received intent: the table at the clock's times holds the cubic's numbers "
                   "bit for bit; other times and Intents without a table are computed")
    {
    }

  private:
    /// \return true if two doubles have the same bits
    static bool Same(double x, double y)
    {
        return std::memcmp(&x, &y, sizeof(double)) == 0;
    }

    void DoRun() override
    {
        RoadGeometry road(5000.0, 3, 3.5, 1, true, 0.0);
        const std::vector<VehicleParams> types = Types();
        const double dt = 0.1;
        // An irregular plan (accelerating, braking, a stop, a lane change) that starts on the
        // clock (step 123) and crosses the seam: every branch of the cubic is exercised.
        std::vector<MscmTrajectoryPoint> pts;
        const double t0 = static_cast<double>(123) * dt;
        double sp = 4960.0;
        const double speeds[] = {22.0, 23.7, 25.1, 24.3, 19.0, 12.2, 5.1, 0.4, 0.0, 0.0, 3.3, 8.0};
        for (uint32_t k = 0; k < 12; ++k)
        {
            if (k > 0)
            {
                sp += 0.25 * (speeds[k - 1] + speeds[k]) + 0.01 * (k % 3); // quantised-looking
            }
            // The last point 0.45 s after the one before: its time is not on the clock.
            pts.push_back({t0 + (k < 11 ? 0.5 * k : 5.45),
                           road.Wrap(sp),
                           static_cast<uint8_t>(k < 6 ? 1 : 2),
                           speeds[k]});
        }
        MscmMessage m = MakeIntent(4, t0, 5.0, pts);
        auto tabled = ReceivedIntent::Create(m, road, types, dt);
        auto plain = ReceivedIntent::Create(m, road, types);
        NS_TEST_ASSERT_MSG_NE(tabled, nullptr, "valid");
        NS_TEST_ASSERT_MSG_NE(plain, nullptr, "valid");
        if (!tabled || !plain)
        {
            return;
        }
        NS_TEST_ASSERT_MSG_EQ(plain->GetGridSize(), 0u, "no grid step, no table");
        // The clock's times within [first point, last point): steps 123 to 177.
        NS_TEST_ASSERT_MSG_EQ(tabled->GetGridSize(), 55u, "5.45 s of 0.1 s steps tabulated");
        uint32_t compared = 0;
        for (uint32_t k = 100; k < 200; ++k)
        {
            for (double offset : {0.0, 0.05, 1e-12})
            {
                const double t = static_cast<double>(k) * dt + offset;
                double s[3];
                double v[3];
                double a[3];
                uint32_t lane[3];
                a[0] = tabled->At(t, s[0], v[0], lane[0]);
                a[1] = tabled->Interpolate(t, s[1], v[1], lane[1]);
                a[2] = plain->At(t, s[2], v[2], lane[2]);
                for (uint32_t r = 1; r < 3; ++r)
                {
                    NS_TEST_ASSERT_MSG_EQ(Same(s[0], s[r]), true, "s at " << t << " vs " << r);
                    NS_TEST_ASSERT_MSG_EQ(Same(v[0], v[r]), true, "v at " << t << " vs " << r);
                    NS_TEST_ASSERT_MSG_EQ(Same(a[0], a[r]), true, "a at " << t << " vs " << r);
                    NS_TEST_ASSERT_MSG_EQ(lane[0], lane[r], "lane at " << t << " vs " << r);
                }
                ++compared;
            }
        }
        NS_TEST_ASSERT_MSG_EQ(compared, 300u, "every time compared");
        // AtStep: the same numbers by the clock's step number, on the table's grid step and on
        // another one (computed then).
        for (double step : {dt, 0.05})
        {
            for (int64_t k = 100; k < 400; ++k)
            {
                double s[2];
                double v[2];
                double a[2];
                uint32_t lane[2];
                a[0] = tabled->At(static_cast<double>(k) * step, s[0], v[0], lane[0]);
                a[1] = tabled->AtStep(k, step, s[1], v[1], lane[1]);
                NS_TEST_ASSERT_MSG_EQ(Same(s[0], s[1]), true, "AtStep s at " << k);
                NS_TEST_ASSERT_MSG_EQ(Same(v[0], v[1]), true, "AtStep v at " << k);
                NS_TEST_ASSERT_MSG_EQ(Same(a[0], a[1]), true, "AtStep a at " << k);
                NS_TEST_ASSERT_MSG_EQ(lane[0], lane[1], "AtStep lane at " << k);
            }
        }
        // A non-finite or non-positive grid step gives no table.
        for (double bad : {0.0, -0.1, std::numeric_limits<double>::infinity()})
        {
            auto in = ReceivedIntent::Create(m, road, types, bad);
            NS_TEST_ASSERT_MSG_EQ((in ? in->GetGridSize() : 9u), 0u, "no table for " << bad);
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The store keeps the newest Intent of each sender and forgets the old ones.
 */
class IntentStoreTestCase : public TestCase
{
  public:
    IntentStoreTestCase()
        : TestCase("intent store: newest by timestamp kept, older rejected, freshness, expiry")
    {
    }

  private:
    void DoRun() override
    {
        RoadGeometry road(5000.0, 3, 3.5, 1, true, 0.0);
        const std::vector<VehicleParams> types = Types();
        auto make = [&](uint32_t sender, double ts) {
            return ReceivedIntent::Create(
                MakeIntent(sender, ts, 5.0, ConstantAcceleration(ts, 100.0, 20.0, 0.0, 0.5, 3, 0)),
                road,
                types);
        };
        IntentStore store;
        NS_TEST_ASSERT_MSG_EQ(store.Add(make(5, 2.0), 2.01), true, "first of sender 5");
        NS_TEST_ASSERT_MSG_EQ(store.Add(make(3, 1.0), 1.01), true, "first of sender 3");
        NS_TEST_ASSERT_MSG_EQ(store.Add(make(5, 1.5), 2.20), false, "older, later: rejected");
        NS_TEST_ASSERT_MSG_EQ(store.Add(make(5, 2.0), 2.30), false, "as old: rejected");
        const IntentStore::Entry* e = store.Find(5);
        NS_TEST_ASSERT_MSG_NE(e, nullptr, "held");
        if (e)
        {
            NS_TEST_ASSERT_MSG_EQ_TOL(e->intent->GetTimestamp(), 2.0, 1e-12, "newest kept");
            NS_TEST_ASSERT_MSG_EQ_TOL(e->receivedAt, 2.01, 1e-12, "its reception time");
        }
        NS_TEST_ASSERT_MSG_EQ(store.Add(make(5, 3.0), 3.01), true, "newer replaces");
        e = store.Find(5);
        NS_TEST_ASSERT_MSG_EQ_TOL((e ? e->intent->GetTimestamp() : 0.0), 3.0, 1e-12, "replaced");
        NS_TEST_ASSERT_MSG_EQ(store.GetN(), 2u, "one entry per sender");
        NS_TEST_ASSERT_MSG_EQ(store.Get(0).sender, 3u, "ascending sender order");
        NS_TEST_ASSERT_MSG_EQ(store.Find(4), nullptr, "unknown sender");

        uint32_t fresh = 0;
        uint32_t freshSender = 0;
        store.ForEachFresh(3.2, 1.5, [&](const IntentStore::Entry& x) {
            ++fresh;
            freshSender = x.sender;
        });
        NS_TEST_ASSERT_MSG_EQ(fresh, 1u, "sender 3 is 2.2 s old, sender 5 0.2 s");
        NS_TEST_ASSERT_MSG_EQ(freshSender, 5u, "the fresh one");
        NS_TEST_ASSERT_MSG_EQ(store.GetN(), 2u, "iterating does not drop");
        NS_TEST_ASSERT_MSG_EQ(store.Expire(3.2, 1.5), 1u, "one expired");
        NS_TEST_ASSERT_MSG_EQ(store.GetN(), 1u, "one left");
        NS_TEST_ASSERT_MSG_EQ(store.Find(3), nullptr, "the old one went");
        NS_TEST_ASSERT_MSG_EQ(store.Expire(4.5, 1.5), 0u, "exactly 1.5 s old is still fresh");
        NS_TEST_ASSERT_MSG_EQ(store.Expire(4.6, 1.5), 1u, "then it goes");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The store against a plain map, over many senders, replacements, rejections, expiries
 * and re-appearances.
 */
class IntentStoreAgainstMapTestCase : public TestCase
{
  public:
    IntentStoreAgainstMapTestCase()
        : TestCase("intent store: lookups, order and expiry agree with a map over 20 000 random "
                   "operations on up to 600 senders")
    {
    }

  private:
    void DoRun() override
    {
        RoadGeometry road(5000.0, 3, 3.5, 1, true, 0.0);
        const std::vector<VehicleParams> types = Types();
        const std::vector<MscmTrajectoryPoint> pts =
            ConstantAcceleration(0.0, 100.0, 20.0, 0.0, 0.5, 3, 0);
        // Senders drawn from a wide, sparse range (vehicle identifiers of a 20 km road and
        // beyond).
        std::mt19937 rng(7);
        std::uniform_int_distribution<uint32_t> pick(0, 599);
        std::vector<uint32_t> ids(600);
        for (uint32_t& id : ids)
        {
            id = std::uniform_int_distribution<uint32_t>(0, 1u << 20)(rng);
        }
        std::map<uint32_t, std::pair<double, double>> ref; // sender -> (timestamp, received)
        IntentStore store;
        double now = 0.0;
        uint32_t mismatches = 0;
        uint32_t expired = 0;
        for (uint32_t op = 0; op < 20000; ++op)
        {
            now += 0.001;
            const uint32_t sender = ids[pick(rng)];
            const uint32_t what = rng() % 100;
            if (what < 80)
            {
                // Mostly fresh Intents; a fifth are older than now (overtaken on the way).
                const double ts = now - ((rng() % 5 == 0) ? 0.5 * (rng() % 4) : 0.0);
                MscmMessage m = MakeIntent(sender, ts, 5.0, pts);
                const bool stored = store.Add(ReceivedIntent::Create(m, road, types), now);
                auto it = ref.find(sender);
                const bool expect = it == ref.end() || ts > it->second.first;
                if (expect)
                {
                    ref[sender] = {ts, now};
                }
                mismatches += stored != expect;
            }
            else if (what < 98)
            {
                const IntentStore::Entry* e = store.Find(sender);
                auto it = ref.find(sender);
                if ((e == nullptr) != (it == ref.end()))
                {
                    ++mismatches;
                }
                else if (e &&
                         (e->sender != sender || e->timestamp != it->second.first ||
                          e->receivedAt != it->second.second || e->intent->GetSender() != sender))
                {
                    ++mismatches;
                }
            }
            else
            {
                const double maxAge = 0.5 + 0.01 * (rng() % 100);
                uint32_t n = 0;
                for (auto it = ref.begin(); it != ref.end();)
                {
                    if (now - it->second.first > maxAge)
                    {
                        it = ref.erase(it);
                        ++n;
                    }
                    else
                    {
                        ++it;
                    }
                }
                const uint32_t dropped = store.Expire(now, maxAge);
                mismatches += dropped != n;
                expired += dropped;
            }
            if (store.GetN() != ref.size())
            {
                ++mismatches;
            }
        }
        NS_TEST_ASSERT_MSG_EQ(mismatches, 0u, "every answer as the map's");
        NS_TEST_ASSERT_MSG_GT(expired, 1000u, "entries expired and senders came back");
        NS_TEST_ASSERT_MSG_GT(ref.size(), 200u, "a store as large as a receiver's");
        uint32_t k = 0;
        bool ordered = store.GetN() == ref.size();
        for (auto it = ref.begin(); ordered && it != ref.end(); ++it, ++k)
        {
            ordered = store.Get(k).sender == it->first;
        }
        NS_TEST_ASSERT_MSG_EQ(ordered, true, "entries in ascending sender order");
        store.Clear();
        NS_TEST_ASSERT_MSG_EQ(store.Find(ids[0]), nullptr, "cleared");
        NS_TEST_ASSERT_MSG_EQ(
            store.Add(ReceivedIntent::Create(MakeIntent(ids[0], now, 5.0, pts), road, types), now),
            true,
            "usable after Clear");
        NS_TEST_ASSERT_MSG_NE(store.Find(ids[0]), nullptr, "found after Clear");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Exact Intents make intent-v2x's forecast of the ego the intent predictor's.
 */
class V2xExactIntentsTestCase : public TestCase
{
  public:
    V2xExactIntentsTestCase()
        : TestCase("intent-v2x with every neighbour's exact future as its Intent forecasts the "
                   "ego as intent does (exactly on the step grid, closely from 0.5 s points)")
    {
    }

  private:
    void DoRun() override
    {
        // An open road, a platoon of cars and trucks at their class's desired speeds (which is
        // all a receiver may assume of them); the ego, a faster car, must pass a truck.
        TrafficState st = MakeWorld(false, 20000.0);
        uint32_t ego = 0;
        for (uint32_t l = 0; l < 3; ++l)
        {
            for (uint32_t k = 0; k < 8; ++k)
            {
                if (l == 2 && k % 3 != 0)
                {
                    continue; // room to overtake
                }
                const bool truck = l < 2 && (k == 2 || k == 5);
                double s = 1000.0 + 48.0 * k + 13.0 * l + (k % 3) * 7.0;
                uint32_t i = AddVehicle(st,
                                        l,
                                        s,
                                        truck ? 21.0 : 24.0 + (k % 4),
                                        (l == 1 && k == 1) ? 38.0 : -1.0,
                                        truck ? 1 : 0);
                if (l == 1 && k == 1)
                {
                    ego = i;
                }
            }
        }
        TrafficStepper stepper;
        const double horizon = 6.0;
        IntentPredictor intent(stepper, 2000.0, 8);
        PredictedScene reference;
        intent.Predict(st, ego, horizon, reference);
        NS_TEST_ASSERT_MSG_EQ(reference.GetN(), st.GetN(), "intent's window holds everyone");
        const Trajectory* ref = Find(reference, st.GetId(ego));
        NS_TEST_ASSERT_MSG_NE(ref, nullptr, "ego predicted");
        if (!ref)
        {
            return;
        }
        uint32_t egoChanges = 0;
        for (uint32_t k = 1; k < ref->GetN(); ++k)
        {
            egoChanges += ref->GetPoint(k).lane != ref->GetPoint(k - 1).lane;
        }
        NS_TEST_ASSERT_MSG_GT(egoChanges, 0u, "the ego's future holds a lane change");

        IntentV2xPredictor::Config config;
        config.dPred = 2000.0;
        config.behind = 8;
        IntentV2xPredictor v2x(stepper, config);
        NS_TEST_ASSERT_MSG_EQ(std::string(v2x.GetName()), "intent-v2x", "name");
        for (uint32_t every : {1u, 5u})
        {
            IntentStore store;
            ExactFutureIntents(st, stepper, horizon, every, store);
            v2x.SetStore(&store);
            PredictedScene scene;
            v2x.Predict(st, ego, horizon, scene);
            NS_TEST_ASSERT_MSG_EQ(std::string(scene.GetSource()), "intent-v2x", "source named");
            NS_TEST_ASSERT_MSG_EQ(scene.GetN(), st.GetN(), "everyone heard is in the window");
            NS_TEST_ASSERT_MSG_EQ(v2x.GetLastHeard(), st.GetN() - 1, "all but the ego heard");
            const Trajectory* tr = Find(scene, st.GetId(ego));
            NS_TEST_ASSERT_MSG_NE(tr, nullptr, "ego predicted");
            if (!tr || tr->GetN() != ref->GetN())
            {
                NS_TEST_ASSERT_MSG_EQ(false, true, "same grid as intent's");
                continue;
            }
            // On the step grid the Intents are the neighbours' states themselves: the ego sees
            // what intent's ego sees, bit for bit. From 0.5 s points a neighbour is off by at
            // most 4 mm per m/s^2 of acceleration change within an interval (the Hermite
            // error, see the manual), and the ego's car following passes on a fraction of it:
            // 0.056 mm measured here; linear interpolation gives 0.25 mm and fails.
            const double tol = every == 1 ? 1e-9 : 1e-4;
            for (uint32_t k = 0; k < ref->GetN(); ++k)
            {
                const TrajectoryPoint& p = tr->GetPoint(k);
                const TrajectoryPoint& q = ref->GetPoint(k);
                NS_TEST_ASSERT_MSG_EQ_TOL(p.s,
                                          q.s,
                                          tol,
                                          "ego position, every " << every << ", k " << k);
                NS_TEST_ASSERT_MSG_EQ_TOL(p.v,
                                          q.v,
                                          tol,
                                          "ego speed, every " << every << ", k " << k);
                NS_TEST_ASSERT_MSG_EQ(p.lane, q.lane, "ego lane, every " << every << ", k " << k);
            }
            // The neighbours are their Intents.
            for (uint32_t i = 0; i < st.GetN(); ++i)
            {
                if (i == ego)
                {
                    continue;
                }
                const Trajectory* n = Find(scene, st.GetId(i));
                const Trajectory* r = Find(reference, st.GetId(i));
                if (!n || !r)
                {
                    NS_TEST_ASSERT_MSG_EQ(false, true, "neighbour " << i << " predicted");
                    continue;
                }
                double s;
                double v;
                uint32_t lane;
                store.Find(st.GetId(i))->intent->At(st.GetTime() + 3.0, s, v, lane);
                NS_TEST_ASSERT_MSG_EQ_TOL(n->GetPoint(30).s, s, 1e-9, "follows its Intent");
                if (every == 1)
                {
                    NS_TEST_ASSERT_MSG_EQ_TOL(n->GetPoint(30).s,
                                              r->GetPoint(30).s,
                                              1e-9,
                                              "= future");
                }
            }
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Lane changes taken in the same step as the ego's decision are seen in the world's
 * order: those of lower identifiers before it, those of higher identifiers after it.
 */
class V2xSameStepTestCase : public TestCase
{
  public:
    V2xSameStepTestCase()
        : TestCase("intent-v2x sees same-step lane changes of the others in identifier order, "
                   "as the traffic takes them")
    {
    }

  private:
    /**
     * \brief Runs intent and intent-v2x (exact Intents on the step grid) for the ego.
     * \param st the world
     * \param ego the ego
     * \param other the vehicle whose lane change at 1 s interferes
     * \param otherFrom its lane before
     * \param otherTo its lane after
     * \param what label
     */
    void Check(const TrafficState& st,
               uint32_t ego,
               uint32_t other,
               uint32_t otherFrom,
               uint32_t otherTo,
               const std::string& what)
    {
        TrafficStepper stepper;
        IntentPredictor intent(stepper, 2000.0, 8);
        PredictedScene reference;
        intent.Predict(st, ego, 3.0, reference);
        const Trajectory* o = Find(reference, st.GetId(other));
        const Trajectory* r = Find(reference, st.GetId(ego));
        if (!o || !r || o->GetN() < 11 || r->GetN() < 11)
        {
            NS_TEST_ASSERT_MSG_EQ(false, true, what << ": predicted");
            return;
        }
        // The scenario holds: the other vehicle changes lanes at the ego's decision step.
        NS_TEST_ASSERT_MSG_EQ(o->GetPoint(9).lane, otherFrom, what << ": before");
        NS_TEST_ASSERT_MSG_EQ(o->GetPoint(10).lane, otherTo, what << ": changes at 1 s");
        IntentStore store;
        ExactFutureIntents(st, stepper, 3.0, 1, store);
        IntentV2xPredictor::Config config;
        config.dPred = 2000.0;
        config.behind = 8;
        IntentV2xPredictor v2x(stepper, config);
        v2x.SetStore(&store);
        PredictedScene scene;
        v2x.Predict(st, ego, 3.0, scene);
        const Trajectory* tr = Find(scene, st.GetId(ego));
        if (!tr || tr->GetN() != r->GetN())
        {
            NS_TEST_ASSERT_MSG_EQ(false, true, what << ": same grid");
            return;
        }
        for (uint32_t k = 0; k < r->GetN(); ++k)
        {
            NS_TEST_ASSERT_MSG_EQ(tr->GetPoint(k).lane, r->GetPoint(k).lane, what << ", k " << k);
            NS_TEST_ASSERT_MSG_EQ_TOL(tr->GetPoint(k).s,
                                      r->GetPoint(k).s,
                                      1e-9,
                                      what << ", k " << k);
        }
    }

    void DoRun() override
    {
        // A: the ego, braking behind a slow truck in lane 0, would move to lane 1 at 1 s; a
        // slower car in lane 2, alongside it by then, moves right into lane 1 at the same
        // step. With the lower identifier the car goes first and the ego's change is unsafe.
        {
            TrafficState st = MakeWorld(false, 20000.0);
            uint32_t car = AddVehicle(st, 2, 1000.0, 24.0);
            AddVehicle(st, 0, 1060.0, 20.0, -1.0, 1);
            uint32_t ego = AddVehicle(st, 0, 1000.0, 30.0, 36.0);
            Check(st, ego, car, 2, 1, "a lower identifier merging into the target lane");
        }
        // B: the ego behind a truck, lane 1 more attractive; a faster car alongside it in
        // lane 1 leaves to lane 2 at 1 s to pass the truck ahead of it (which a car beside it
        // keeps from moving right). With the higher identifier the car goes after the ego's
        // decision, which still sees it alongside.
        {
            TrafficState st = MakeWorld(false, 20000.0);
            AddVehicle(st, 0, 1050.0, 19.0, -1.0, 1);
            uint32_t ego = AddVehicle(st, 0, 1000.0, 20.0, 36.0);
            AddVehicle(st, 1, 1100.0, 19.0, -1.0, 1);
            AddVehicle(st, 0, 1102.0, 19.0);
            uint32_t car = AddVehicle(st, 1, 998.0, 25.0, 40.0);
            Check(st, ego, car, 1, 2, "a higher identifier leaving the target lane");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Without Intents, what the ego knows of the others is the baseline's.
 */
class V2xNoIntentsTestCase : public TestCase
{
  public:
    V2xNoIntentsTestCase()
        : TestCase("intent-v2x without Intents: the neighbours are the baseline's, at constant "
                   "speed; Intents of the ego itself and of the other direction are not used")
    {
    }

  private:
    void DoRun() override
    {
        // Periodic traffic on both carriageways, the ego in the right lane at the seam; gaps
        // and speeds such that nobody needs to brake hard (the baseline's world).
        TrafficState st(RoadGeometry(2000.0, 3, 3.5, 2, true, 3.0));
        st.SetTypes(Types());
        auto add = [&st](uint32_t dir, uint32_t lane, double s, double v, uint32_t type) {
            TrafficState::VehicleInit init;
            init.id = st.GetN();
            init.type = type;
            init.direction = dir;
            init.lane = lane;
            init.position = s;
            init.speed = v;
            init.desiredSpeed = st.GetTypes()[type].desiredSpeed + 1.0 + init.id % 3;
            return st.Add(init);
        };
        uint32_t ego = 0;
        for (uint32_t dir = 0; dir < 2; ++dir)
        {
            for (uint32_t l = 0; l < 3; ++l)
            {
                for (uint32_t k = 0; k < 10; ++k)
                {
                    uint32_t type = (l == 0 && k % 4 == 1) ? 1 : 0;
                    uint32_t i =
                        add(dir, l, 1790.0 + 70.0 * k + 23.0 * l, 21.0 + 0.3 * (k % 3), type);
                    if (dir == 0 && l == 0 && k == 3)
                    {
                        ego = i;
                    }
                }
            }
        }
        TrafficStepper stepper;
        ConstantSpeedPredictor baseline;
        PredictedScene expected;
        baseline.Predict(st, ego, 6.0, expected);

        IntentV2xPredictor v2x(stepper);
        // Intents the ego must not use: its own, and one from the other carriageway.
        IntentStore store;
        store.Add(ReceivedIntent::Create(MakeIntent(st.GetId(ego),
                                                    st.GetTime(),
                                                    5.0,
                                                    ConstantAcceleration(st.GetTime(),
                                                                         st.GetPosition(ego),
                                                                         st.GetSpeed(ego),
                                                                         -3.0,
                                                                         0.5,
                                                                         11,
                                                                         0)),
                                         st.GetRoad(),
                                         st.GetTypes()),
                  st.GetTime());
        const uint32_t opposite = st.GetN() - 1;
        MscmMessage other = MakeIntent(st.GetId(opposite),
                                       st.GetTime(),
                                       5.0,
                                       ConstantAcceleration(st.GetTime(),
                                                            st.GetPosition(opposite),
                                                            st.GetSpeed(opposite),
                                                            -3.0,
                                                            0.5,
                                                            11,
                                                            0));
        other.state.direction = 1;
        store.Add(ReceivedIntent::Create(other, st.GetRoad(), st.GetTypes()), st.GetTime());
        NS_TEST_ASSERT_MSG_EQ(store.GetN(), 2u, "both stored");
        const IntentStore* stores[] = {nullptr, &store};
        for (const IntentStore* s : stores)
        {
            v2x.SetStore(s);
            PredictedScene scene;
            v2x.Predict(st, ego, 6.0, scene);
            NS_TEST_ASSERT_MSG_EQ(scene.GetN(), expected.GetN(), "the baseline's vehicles");
            NS_TEST_ASSERT_MSG_EQ(v2x.GetLastHeard(), 0u, "nobody heard");
            for (uint32_t k = 0; k < expected.GetN(); ++k)
            {
                const Trajectory& b = expected.GetTrajectory(k);
                if (b.GetVehicleId() == st.GetId(ego))
                {
                    continue; // the ego is driven by its own model, not by the baseline
                }
                const Trajectory* n = Find(scene, b.GetVehicleId());
                if (!n || n->GetN() != b.GetN())
                {
                    NS_TEST_ASSERT_MSG_EQ(false, true, "vehicle " << b.GetVehicleId());
                    continue;
                }
                for (uint32_t j = 0; j < b.GetN(); ++j)
                {
                    NS_TEST_ASSERT_MSG_EQ_TOL(n->GetPoint(j).s, b.GetPoint(j).s, 1e-9, "s");
                    NS_TEST_ASSERT_MSG_EQ_TOL(n->GetPoint(j).v, b.GetPoint(j).v, 1e-12, "v");
                    NS_TEST_ASSERT_MSG_EQ(n->GetPoint(j).lane, b.GetPoint(j).lane, "lane");
                }
                const uint32_t type = st.GetType(st.IndexOf(b.GetVehicleId()));
                NS_TEST_ASSERT_MSG_EQ_TOL(scene.GetDesiredSpeed(scene.Find(b.GetVehicleId())),
                                          st.GetTypes()[type].desiredSpeed,
                                          1e-12,
                                          "a neighbour's desired speed: its class's default");
            }
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief An Intent older than maxIntentAge is ignored.
 */
class V2xStaleIntentTestCase : public TestCase
{
  public:
    V2xStaleIntentTestCase()
        : TestCase("intent-v2x ignores an Intent older than maxIntentAge; the age at use of the "
                   "ones it follows")
    {
    }

  private:
    void DoRun() override
    {
        TrafficState st = MakeWorld(true);
        uint32_t ego = AddVehicle(st, 0, 1000.0, 25.0);
        uint32_t lead = AddVehicle(st, 0, 1100.0, 25.0);
        for (int k = 0; k < 30; ++k)
        {
            TrafficStepper().Step(st); // the clock at 3 s
        }
        TrafficStepper stepper;
        IntentV2xPredictor v2x(stepper); // maxIntentAge 1.5 s
        for (double age : {1.4, 1.6})
        {
            // Planned at now - age: braking at 2 m/s^2 from then on.
            const double t0 = st.GetTime() - age;
            const double v0 = st.GetSpeed(lead) + 2.0 * age;
            const double s0 = st.GetPosition(lead) - v0 * age + age * age;
            IntentStore store;
            store.Add(ReceivedIntent::Create(
                          MakeIntent(st.GetId(lead),
                                     t0,
                                     5.0,
                                     ConstantAcceleration(t0, s0, v0, -2.0, 0.5, 11, 0)),
                          st.GetRoad(),
                          st.GetTypes()),
                      t0 + 0.01);
            v2x.SetStore(&store);
            std::vector<double> ages;
            v2x.SetAgeObserver([&ages](double a) { ages.push_back(a); });
            PredictedScene scene;
            v2x.Predict(st, ego, 5.0, scene);
            // Intent age at use: the Intent followed, at its age; a stale one is not used.
            NS_TEST_ASSERT_MSG_EQ(ages.size(), (age < 1.5 ? 1u : 0u), "ages observed");
            if (!ages.empty())
            {
                NS_TEST_ASSERT_MSG_EQ_TOL(ages[0], age, 1e-9, "its age at use");
            }
            const Trajectory* l = Find(scene, st.GetId(lead));
            NS_TEST_ASSERT_MSG_NE(l, nullptr, "the leader is sensed in any case");
            if (!l)
            {
                continue;
            }
            const double t = 2.0;
            const double sBraking = st.GetPosition(lead) + st.GetSpeed(lead) * t - t * t;
            const double sConstant = st.GetPosition(lead) + st.GetSpeed(lead) * t;
            NS_TEST_ASSERT_MSG_EQ_TOL(l->GetPoint(20).s,
                                      (age < 1.5 ? sBraking : sConstant),
                                      1e-6,
                                      (age < 1.5 ? "fresh: followed" : "stale: constant speed"));
            NS_TEST_ASSERT_MSG_EQ(v2x.GetLastHeard(), (age < 1.5 ? 1u : 0u), "heard count");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief A planned lane change of a heard vehicle into an unsafe gap waits until it is safe.
 */
class V2xUnsafeLaneChangeTestCase : public TestCase
{
  public:
    V2xUnsafeLaneChangeTestCase()
        : TestCase("intent-v2x: a heard vehicle's planned lane change is taken only when the "
                   "traffic's safety criterion holds in the ego's view")
    {
    }

  private:
    void DoRun() override
    {
        for (double ahead : {2.0, 60.0})
        {
            // The ego in lane 1; a car in lane 0 `ahead` metres in front announces a change to
            // lane 1 at 1 s (planned on what it knew: the ego elsewhere).
            TrafficState st = MakeWorld(true);
            uint32_t ego = AddVehicle(st, 1, 1000.0, 25.0, 25.0);
            uint32_t car = AddVehicle(st, 0, 1000.0 + ahead, 25.0, 25.0);
            auto pts = ConstantAcceleration(0.0, 1000.0 + ahead, 25.0, 0.0, 0.5, 11, 0);
            for (uint32_t k = 2; k < pts.size(); ++k)
            {
                pts[k].lane = 1;
            }
            IntentStore store;
            store.Add(ReceivedIntent::Create(MakeIntent(st.GetId(car), 0.0, 5.0, pts),
                                             st.GetRoad(),
                                             st.GetTypes()),
                      0.0);
            TrafficStepper stepper;
            IntentV2xPredictor v2x(stepper);
            v2x.SetStore(&store);
            PredictedScene scene;
            v2x.Predict(st, ego, 5.0, scene);
            const Trajectory* c = Find(scene, st.GetId(car));
            const Trajectory* e = Find(scene, st.GetId(ego));
            if (!c || !e || c->GetN() < 51 || e->GetN() < 51)
            {
                NS_TEST_ASSERT_MSG_EQ(false, true, "predicted");
                continue;
            }
            if (ahead < 10.0)
            {
                NS_TEST_ASSERT_MSG_EQ(c->GetPoint(30).lane, 0u, "alongside: it waits");
                NS_TEST_ASSERT_MSG_GT(e->GetPoint(50).v, 24.0, "and the ego does not brake");
            }
            else
            {
                NS_TEST_ASSERT_MSG_EQ(c->GetPoint(9).lane, 0u, "before its planned change");
                NS_TEST_ASSERT_MSG_EQ(c->GetPoint(10).lane, 1u, "60 m ahead: it changes at 1 s");
            }
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The planned trajectory: a straight line alone, braking behind a braking leader.
 */
class V2xPlanTestCase : public TestCase
{
  public:
    V2xPlanTestCase()
        : TestCase("intent-v2x plan: a lone vehicle at its desired speed plans a straight line "
                   "across the seam; a braking leader's Intent makes the plan brake")
    {
    }

  private:
    void DoRun() override
    {
        TrafficStepper stepper;
        IntentV2xPredictor v2x(stepper);
        std::vector<MscmTrajectoryPoint> plan;

        // Alone at its desired speed: IDM's free acceleration is zero.
        TrafficState st = MakeWorld(true);
        const double v0 = 30.0;
        uint32_t ego = AddVehicle(st, 0, 4950.0, v0, v0);
        st.SetClock(12.3, 123);
        v2x.Plan(st, ego, 5.0, 0.5, plan);
        NS_TEST_ASSERT_MSG_EQ(plan.size(), 11u, "a point every 0.5 s over 5 s");
        for (uint32_t k = 0; k < plan.size(); ++k)
        {
            NS_TEST_ASSERT_MSG_EQ_TOL(plan[k].t, 12.3 + 0.5 * k, 1e-9, "state clock");
            NS_TEST_ASSERT_MSG_EQ_TOL(plan[k].s, 4950.0 + v0 * 0.5 * k, 1e-9, "straight line");
            NS_TEST_ASSERT_MSG_EQ_TOL(plan[k].v, v0, 1e-12, "constant speed");
            NS_TEST_ASSERT_MSG_EQ(plan[k].lane, 0u, "its lane");
        }

        // One lane (no escape by a lane change), a leader 60 m ahead at the same speed; the
        // ego's own desired speed is higher.
        TrafficState br = MakeWorld(true, 5000.0, 1);
        ego = AddVehicle(br, 0, 1000.0, 30.0, 36.0);
        uint32_t lead = AddVehicle(br, 0, 1065.0, 30.0);
        v2x.SetStore(nullptr);
        v2x.Plan(br, ego, 5.0, 0.5, plan);
        const double vUnheard = plan.empty() ? 0.0 : plan.back().v;
        IntentStore store;
        store.Add(ReceivedIntent::Create(MakeIntent(br.GetId(lead),
                                                    br.GetTime(),
                                                    5.0,
                                                    ConstantAcceleration(br.GetTime(),
                                                                         br.GetPosition(lead),
                                                                         30.0,
                                                                         -3.0,
                                                                         0.5,
                                                                         11,
                                                                         0)),
                                         br.GetRoad(),
                                         br.GetTypes()),
                  br.GetTime());
        v2x.SetStore(&store);
        v2x.Plan(br, ego, 5.0, 0.5, plan);
        NS_TEST_ASSERT_MSG_EQ(plan.size(), 11u, "11 points");
        if (plan.size() != 11)
        {
            return;
        }
        NS_TEST_ASSERT_MSG_GT(vUnheard, 28.0, "unheard leader at constant speed: no braking");
        // The leader is at 15 m/s at 5 s; IDM follows it with a lag (20.5 m/s measured).
        NS_TEST_ASSERT_MSG_LT(plan.back().v, 22.0, "heard braking leader: the plan brakes");
        for (uint32_t k = 1; k < plan.size(); ++k)
        {
            NS_TEST_ASSERT_MSG_LT(plan[k].v, plan[k - 1].v + 1e-9, "braking, never speeding up");
            const double sLead = 1065.0 + 30.0 * 0.5 * k - 1.5 * (0.5 * k) * (0.5 * k);
            NS_TEST_ASSERT_MSG_GT(sLead - 5.0 - plan[k].s, 2.0, "keeps a gap to the leader");
            NS_TEST_ASSERT_MSG_EQ(plan[k].lane, 0u, "stays in its lane");
        }
    }
};

/**
 * \brief The scene of the planning loops: a 2 km road, one direction, 25 vehicles per km and
 * lane (RngRun 5, the global run restored), 30 s after the start.
 * \param world set to the traffic state
 * \param stepper set to its stepper
 * \return the largest vehicle identifier
 */
static uint32_t
LoopScene(TrafficState& world, TrafficStepper& stepper)
{
    uint64_t oldRun = RngSeedManager::GetRun();
    RngSeedManager::SetRun(5);
    HighwayTrafficHelper helper;
    helper.SetTrafficAttribute("Density", DoubleValue(25.0));
    helper.SetTrafficAttribute("Directions", UintegerValue(1));
    helper.SetTrafficAttribute("RoadLength", DoubleValue(2000.0));
    Ptr<HighwayTraffic> traffic = helper.Create(0);
    RngSeedManager::SetRun(oldRun);
    world = traffic->GetState();
    stepper = traffic->GetStepper();
    for (int k = 0; k < 300; ++k)
    {
        stepper.Step(world); // leave the initial state behind
    }
    uint32_t maxId = 0;
    for (uint32_t i = 0; i < world.GetN(); ++i)
    {
        maxId = std::max(maxId, world.GetId(i));
    }
    return maxId;
}

/**
 * \brief The Intent a vehicle of the planning loops sends with its plan.
 * \param world the traffic state
 * \param i the sender's index
 * \param plan its planned trajectory
 * \return the message
 */
static MscmMessage
LoopIntent(const TrafficState& world, uint32_t i, const std::vector<MscmTrajectoryPoint>& plan)
{
    MscmMessage m;
    m.type = MscmMessage::INTENT;
    m.timestamp = world.GetTime();
    m.source = world.GetId(i);
    m.state.lane = static_cast<uint8_t>(world.GetLane(i));
    m.state.position = world.GetPosition(i);
    m.state.speed = world.GetSpeed(i);
    m.state.length = world.GetLength(i);
    m.trajectory = plan;
    return m;
}

/**
 * \ingroup intent-sharing-tests
 * \brief The planner's fast path (tabulated Intents, the ego's trajectory alone) gives the
 * reference computation's plans and forecasts bit for bit, through the feedback loop.
 */
class V2xFastPathTestCase : public TestCase
{
  public:
    V2xFastPathTestCase()
        : TestCase("intent-v2x: plans and forecasts from tabulated Intents, recording the ego "
                   "alone, are the reference computation's bit for bit, over 3 s of the loop "
                   "at 25 vehicles per km and lane")
    {
    }

  private:
    /// \return true if two doubles have the same bits
    static bool Same(double x, double y)
    {
        return std::memcmp(&x, &y, sizeof(double)) == 0;
    }

    void DoRun() override
    {
        TrafficState world;
        TrafficStepper stepper;
        const uint32_t maxId = LoopScene(world, stepper);
        const RoadGeometry& road = world.GetRoad();
        const double dt = stepper.GetConfig().timeStep;
        // Two copies of the loop: fast (tabulated Intents, Plan) and reference (Intents
        // without a table, Predict's full scene sampled by SampleEgo).
        std::vector<IntentStore> fastStores(maxId + 1);
        std::vector<IntentStore> refStores(maxId + 1);
        IntentV2xPredictor fast(stepper);
        IntentV2xPredictor ref(stepper);
        std::vector<MscmTrajectoryPoint> fastPlan;
        std::vector<MscmTrajectoryPoint> refPlan;
        PredictedScene fastScene;
        PredictedScene refScene;
        uint64_t points = 0;
        uint64_t differ = 0;
        uint64_t heard = 0;
        uint64_t tabulated = 0;
        uint64_t scenePoints = 0;
        uint64_t sceneDiffer = 0;
        uint64_t intentDiffer = 0;
        for (uint32_t round = 0; round < 15; ++round)
        {
            // A fifth of the vehicles plans and broadcasts every 0.2 s (each once a second).
            for (uint32_t i = 0; i < world.GetN(); ++i)
            {
                if (world.GetParams(i).IsObstacle() || (world.GetId(i) + round) % 5 != 0)
                {
                    continue;
                }
                const uint32_t id = world.GetId(i);
                fast.SetStore(&fastStores[id]);
                fast.Plan(world, i, 6.0, 0.5, fastPlan);
                heard += fast.GetLastHeard();
                ref.SetStore(&refStores[id]);
                ref.Predict(world, i, 6.0, refScene);
                IntentV2xPredictor::SampleEgo(refScene, 6.0, 0.5, refPlan);
                if (fastPlan.size() != refPlan.size())
                {
                    ++differ;
                    continue;
                }
                const uint64_t differBefore = differ;
                for (size_t k = 0; k < fastPlan.size(); ++k)
                {
                    ++points;
                    differ +=
                        !Same(fastPlan[k].t, refPlan[k].t) || !Same(fastPlan[k].s, refPlan[k].s) ||
                        !Same(fastPlan[k].v, refPlan[k].v) || fastPlan[k].lane != refPlan[k].lane;
                }
                MscmMessage m = LoopIntent(world, i, fastPlan);
                auto fastIntent = ReceivedIntent::Create(m, road, world.GetTypes(), dt);
                m.trajectory = refPlan;
                auto refIntent = ReceivedIntent::Create(m, road, world.GetTypes());
                tabulated += fastIntent ? fastIntent->GetGridSize() : 0;
                if (fastIntent && refIntent && differ == differBefore)
                {
                    for (uint64_t k = world.GetStep(); k < world.GetStep() + 80; ++k)
                    {
                        const double t = static_cast<double>(k) * dt;
                        double s[2];
                        double v[2];
                        double a[2];
                        uint32_t lane[2];
                        a[0] = fastIntent->At(t, s[0], v[0], lane[0]);
                        a[1] = refIntent->At(t, s[1], v[1], lane[1]);
                        intentDiffer += !Same(s[0], s[1]) || !Same(v[0], v[1]) ||
                                        !Same(a[0], a[1]) || lane[0] != lane[1];
                    }
                }
                for (uint32_t j = 0; j < world.GetN(); ++j)
                {
                    if (j != i &&
                        std::abs(road.Signed(world.GetPosition(i), world.GetPosition(j))) <= 500.0)
                    {
                        fastStores[world.GetId(j)].Add(fastIntent, world.GetTime());
                        refStores[world.GetId(j)].Add(refIntent, world.GetTime());
                    }
                }
            }
            // The trigger checks' forecasts: every scene trajectory of a few egos.
            for (uint32_t i = round; i < world.GetN(); i += 37)
            {
                fast.SetStore(&fastStores[world.GetId(i)]);
                fast.Predict(world, i, 6.0, fastScene);
                ref.SetStore(&refStores[world.GetId(i)]);
                ref.Predict(world, i, 6.0, refScene);
                if (fastScene.GetN() != refScene.GetN())
                {
                    ++sceneDiffer;
                    continue;
                }
                for (uint32_t r = 0; r < fastScene.GetN(); ++r)
                {
                    const Trajectory& a = fastScene.GetTrajectory(r);
                    const Trajectory& b = refScene.GetTrajectory(r);
                    sceneDiffer += a.GetVehicleId() != b.GetVehicleId() || a.GetN() != b.GetN();
                    for (uint32_t k = 0; k < std::min(a.GetN(), b.GetN()); ++k)
                    {
                        ++scenePoints;
                        sceneDiffer += !Same(a.GetPoint(k).s, b.GetPoint(k).s) ||
                                       !Same(a.GetPoint(k).v, b.GetPoint(k).v) ||
                                       !Same(a.GetPoint(k).a, b.GetPoint(k).a) ||
                                       a.GetPoint(k).lane != b.GetPoint(k).lane;
                    }
                }
            }
            stepper.Step(world);
            stepper.Step(world);
        }
        NS_TEST_ASSERT_MSG_GT(points, 1000u, "plans compared");
        NS_TEST_ASSERT_MSG_GT(heard, 1000u, "the plans followed Intents");
        NS_TEST_ASSERT_MSG_GT(tabulated, 1000u, "the fast loop's Intents were tabulated");
        NS_TEST_ASSERT_MSG_EQ(intentDiffer, 0u, "Intent states that differ, table or not");
        NS_TEST_ASSERT_MSG_EQ(differ, 0u, "plan points that differ in any bit");
        NS_TEST_ASSERT_MSG_GT(scenePoints, 10000u, "forecast points compared");
        NS_TEST_ASSERT_MSG_EQ(sceneDiffer, 0u, "forecast points that differ in any bit");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The plan's window approximation (PlanAhead): plans from the nearest known vehicles
 * ahead in each lane stay within a stated tolerance of the whole window's, over 3 s of the
 * loop at 25 vehicles per km and lane; fewer vehicles err more.
 */
class V2xPlanAheadTestCase : public TestCase
{
  public:
    V2xPlanAheadTestCase()
        : TestCase("intent-v2x: plans from the 4 nearest known vehicles ahead per lane are "
                   "within 0.5 m and 0.1 m per s of the whole window's in 99 % of plans, and "
                   "differ more with 1")
    {
    }

  private:
    /// Deviations of the approximate plans from the whole window's.
    struct Deviations
    {
        std::vector<double> ds; //!< per plan, the largest position difference [m]
        std::vector<double> dv; //!< per plan, the largest speed difference [m/s]
        uint32_t lanes = 0;     //!< plans with a point in another lane
        uint32_t plans = 0;     //!< plans compared
        uint32_t same = 0;      //!< plans identical bit for bit

        /// \return the q-quantile (nearest rank) of x
        static double Quantile(std::vector<double> x, double q)
        {
            std::sort(x.begin(), x.end());
            const auto r = static_cast<size_t>(std::ceil(q * static_cast<double>(x.size())));
            return x[std::max<size_t>(r, 1) - 1];
        }
    };

    /**
     * \param ahead the approximation's vehicles per lane
     * \return the deviations of its plans from the whole window's
     */
    static Deviations Compare(uint32_t ahead)
    {
        TrafficState world;
        TrafficStepper stepper;
        const uint32_t maxId = LoopScene(world, stepper);
        const RoadGeometry& road = world.GetRoad();
        const double dt = stepper.GetConfig().timeStep;
        // Everyone hears the whole window's plans (the Intents a run would carry).
        std::vector<IntentStore> stores(maxId + 1);
        IntentV2xPredictor planner(stepper);
        std::vector<MscmTrajectoryPoint> full;
        std::vector<MscmTrajectoryPoint> approx;
        Deviations dev;
        for (uint32_t round = 0; round < 15; ++round)
        {
            for (uint32_t i = 0; i < world.GetN(); ++i)
            {
                if (world.GetParams(i).IsObstacle() || (world.GetId(i) + round) % 5 != 0)
                {
                    continue;
                }
                const uint32_t id = world.GetId(i);
                planner.SetStore(&stores[id]);
                planner.Plan(world, i, 6.0, 0.5, approx, ahead);
                planner.Plan(world, i, 6.0, 0.5, full);
                if (full.size() != approx.size() || full.empty())
                {
                    continue;
                }
                double ds = 0.0;
                double dv = 0.0;
                bool lane = false;
                bool same = true;
                for (size_t k = 0; k < full.size(); ++k)
                {
                    ds = std::max(ds, std::abs(full[k].s - approx[k].s));
                    dv = std::max(dv, std::abs(full[k].v - approx[k].v));
                    lane = lane || full[k].lane != approx[k].lane;
                    same = same && full[k].s == approx[k].s && full[k].v == approx[k].v;
                }
                dev.ds.push_back(ds);
                dev.dv.push_back(dv);
                dev.lanes += lane;
                dev.same += same;
                ++dev.plans;
                const MscmMessage m = LoopIntent(world, i, full);
                auto intent = ReceivedIntent::Create(m, road, world.GetTypes(), dt);
                for (uint32_t j = 0; j < world.GetN(); ++j)
                {
                    if (j != i &&
                        std::abs(road.Signed(world.GetPosition(i), world.GetPosition(j))) <= 500.0)
                    {
                        stores[world.GetId(j)].Add(intent, world.GetTime());
                    }
                }
            }
            stepper.Step(world);
            stepper.Step(world);
        }
        return dev;
    }

    void DoRun() override
    {
        const Deviations four = Compare(4);
        const Deviations one = Compare(1);
        NS_TEST_ASSERT_MSG_GT(four.plans, 400u, "plans compared");
        // Measured: with 4 (and 3) every plan is the whole window's bit for bit; with 2, 2 of
        // 450 differ (0.64 m); with 1, 61 differ (p99 3.2 m, 63 with another lane).
        NS_TEST_ASSERT_MSG_LT_OR_EQ(Deviations::Quantile(four.ds, 0.99), 0.5, "position, p99");
        NS_TEST_ASSERT_MSG_LT_OR_EQ(Deviations::Quantile(four.dv, 0.99), 0.1, "speed, p99");
        NS_TEST_ASSERT_MSG_LT_OR_EQ(four.lanes, four.plans / 100, "plans in another lane");
        NS_TEST_ASSERT_MSG_GT(Deviations::Quantile(one.ds, 0.99),
                              1.0,
                              "1 ahead: the window matters");
        NS_TEST_ASSERT_MSG_GT(one.lanes, 0u, "1 ahead: plans change lanes");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Over-the-air intent sharing suite.
 */
class IntentV2xTestSuite : public TestSuite
{
  public:
    IntentV2xTestSuite()
        : TestSuite("intent-sharing-intent-v2x", UNIT)
    {
        AddTestCase(new ReceivedIntentTestCase, TestCase::QUICK);
        AddTestCase(new ReceivedIntentGridTestCase, TestCase::QUICK);
        AddTestCase(new IntentStoreTestCase, TestCase::QUICK);
        AddTestCase(new IntentStoreAgainstMapTestCase, TestCase::QUICK);
        AddTestCase(new V2xExactIntentsTestCase, TestCase::QUICK);
        AddTestCase(new V2xSameStepTestCase, TestCase::QUICK);
        AddTestCase(new V2xNoIntentsTestCase, TestCase::QUICK);
        AddTestCase(new V2xStaleIntentTestCase, TestCase::QUICK);
        AddTestCase(new V2xUnsafeLaneChangeTestCase, TestCase::QUICK);
        AddTestCase(new V2xPlanTestCase, TestCase::QUICK);
        AddTestCase(new V2xFastPathTestCase, TestCase::QUICK);
        AddTestCase(new V2xPlanAheadTestCase, TestCase::QUICK);
    }
};

static IntentV2xTestSuite g_intentV2xTestSuite; //!< Static variable for registration
