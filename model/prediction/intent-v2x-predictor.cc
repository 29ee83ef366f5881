/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "intent-v2x-predictor.h"

#include "received-intent.h"

#include "ns3/mobil-model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ns3
{

IntentV2xPredictor::IntentV2xPredictor(const TrafficStepper& stepper)
    : IntentV2xPredictor(stepper, Config())
{
}

IntentV2xPredictor::IntentV2xPredictor(const TrafficStepper& stepper, const Config& config)
    : m_source(&stepper),
      m_stepper(stepper.GetConfig())
{
    SetConfig(config);
}

void
IntentV2xPredictor::SetConfig(const Config& config)
{
    if (!(config.dPred > 0.0) || !std::isfinite(config.dPred))
    {
        throw std::invalid_argument("IntentV2xPredictor: dPred must be finite and > 0 m");
    }
    if (!(config.maxIntentAge >= 0.0))
    {
        throw std::invalid_argument("IntentV2xPredictor: maxIntentAge must be >= 0 s");
    }
    if (!(config.sensorRange > 0.0))
    {
        throw std::invalid_argument("IntentV2xPredictor: sensorRange must be > 0 m");
    }
    m_config = config;
}

void
IntentV2xPredictor::Select(const TrafficState& world, uint32_t ego)
{
    const RoadGeometry& road = world.GetRoad();
    const uint32_t lanes = road.GetLanesPerDirection();
    const uint32_t dir = world.GetDirection(ego);
    const uint32_t egoId = world.GetId(ego);
    const double sEgo = world.GetPosition(ego);
    const double now = world.GetTime();
    const auto nTypes = static_cast<uint32_t>(world.GetTypes().size());
    m_candidates.clear();

    // 1. What the sensors see now: position, speed, lane and class of the nearest vehicles.
    NearestNeighbours(world, ego, STUDY, m_sensed);
    for (uint32_t j : m_sensed)
    {
        if (j == ego)
        {
            continue;
        }
        const double d = road.Signed(sEgo, world.GetPosition(j));
        if (std::abs(d) > m_config.sensorRange)
        {
            continue;
        }
        m_candidates.push_back({world.GetId(j),
                                world.GetType(j),
                                world.GetLane(j),
                                world.GetPosition(j),
                                world.GetSpeed(j),
                                0.0,
                                d,
                                true,
                                true,
                                nullptr,
                                0.0,
                                0.0});
    }
    const size_t nSensed = m_candidates.size();

    // 2. What was heard: each fresh Intent of the ego's direction, aligned to now.
    if (m_store)
    {
        m_store->ForEachFresh(now, m_config.maxIntentAge, [&](const IntentStore::Entry& e) {
            const ReceivedIntent& in = *e.intent;
            if (in.GetSender() == egoId || in.GetDirection() != dir || in.GetType() >= nTypes)
            {
                return;
            }
            double s;
            double v;
            uint32_t lane;
            const double a = in.At(now, s, v, lane);
            s = road.Wrap(s);
            const double d = road.Signed(sEgo, s);
            for (size_t k = 0; k < nSensed; ++k)
            {
                Candidate& c = m_candidates[k];
                if (c.id == in.GetSender())
                {
                    // Sensed and heard: its plan says more than its current speed. Anchored,
                    // the plan is shifted to start where the sensors see the vehicle now
                    // (an Intent may be up to the tracking thresholds off); a plan whose lane
                    // now is not the sensed one is not trusted.
                    if (!m_config.anchorToSensors)
                    {
                        c.lane = lane;
                        c.s = s;
                        c.v = v;
                        c.d = d;
                    }
                    else if (lane != c.lane)
                    {
                        return;
                    }
                    else
                    {
                        c.ds = road.Signed(s, c.s);
                        c.dv = c.v - v;
                    }
                    c.a = a;
                    c.intent = &in;
                    return;
                }
            }
            m_candidates.push_back(
                {in.GetSender(), in.GetType(), lane, s, v, a, d, false, false, &in, 0.0, 0.0});
        });
    }

    // 3. The window: the sensed vehicles, the heard ones up to dPred ahead and the first heard
    // beyond it in each lane, and the `behind` nearest known ones behind in each lane.
    m_edge.assign(lanes, TrafficState::NONE);
    m_order.clear();
    for (uint32_t k = 0; k < m_candidates.size(); ++k)
    {
        Candidate& c = m_candidates[k];
        if (c.lane >= lanes)
        {
            continue;
        }
        if (c.d > 0.0)
        {
            if (c.d <= m_config.dPred)
            {
                c.keep = true;
            }
            else if (!c.sensed && (m_edge[c.lane] == TrafficState::NONE ||
                                   c.d < m_candidates[m_edge[c.lane]].d ||
                                   (c.d == m_candidates[m_edge[c.lane]].d &&
                                    c.id < m_candidates[m_edge[c.lane]].id)))
            {
                m_edge[c.lane] = k;
            }
        }
        else
        {
            m_order.push_back(k);
        }
    }
    for (uint32_t e : m_edge)
    {
        if (e != TrafficState::NONE)
        {
            m_candidates[e].keep = true;
        }
    }
    // Behind: the `behind` nearest in each lane.
    RankNearestPerLane();
    for (size_t r = 0; r < m_order.size(); ++r)
    {
        if (m_rank[r] < m_config.behind)
        {
            m_candidates[m_order[r]].keep = true;
        }
    }
}

void
IntentV2xPredictor::RankNearestPerLane()
{
    // Nearest first in each lane (all of one side of the ego: ahead, or behind), the identifier
    // breaking ties, for determinism.
    std::sort(m_order.begin(), m_order.end(), [this](uint32_t x, uint32_t y) {
        const Candidate& a = m_candidates[x];
        const Candidate& b = m_candidates[y];
        if (a.lane != b.lane)
        {
            return a.lane < b.lane;
        }
        if (a.d != b.d)
        {
            return std::abs(a.d) < std::abs(b.d);
        }
        return a.id < b.id;
    });
    m_rank.resize(m_order.size());
    for (size_t r = 0; r < m_order.size(); ++r)
    {
        const bool first =
            r == 0 || m_candidates[m_order[r - 1]].lane != m_candidates[m_order[r]].lane;
        m_rank[r] = first ? 0 : m_rank[r - 1] + 1;
    }
}

void
IntentV2xPredictor::KeepNearestAhead(uint32_t ahead, uint32_t lanes)
{
    m_order.clear();
    for (uint32_t k = 0; k < m_candidates.size(); ++k)
    {
        const Candidate& c = m_candidates[k];
        if (c.keep && c.d > 0.0 && c.lane < lanes)
        {
            m_order.push_back(k);
        }
    }
    RankNearestPerLane();
    for (size_t r = 0; r < m_order.size(); ++r)
    {
        if (m_rank[r] >= ahead)
        {
            m_candidates[m_order[r]].keep = false;
        }
    }
}

void
IntentV2xPredictor::Tabulate(uint64_t step0, uint32_t steps)
{
    // Intent by Intent, step by step: each Intent's table is read in order, so the memory
    // behind it streams in instead of costing a cache miss per vehicle and step.
    const double dt = m_stepper.GetConfig().timeStep;
    const auto h = static_cast<uint32_t>(m_heard.size());
    m_futureTime.resize(steps);
    m_future.resize(static_cast<size_t>(steps) * h);
    for (uint32_t k = 0; k < steps; ++k)
    {
        // The window's clock after k + 1 steps, as TrafficStepper::Move sets it.
        m_futureTime[k] = static_cast<double>(step0 + k + 1) * dt;
    }
    for (uint32_t r = 0; r < h; ++r)
    {
        const uint32_t i = m_heard[r];
        const ReceivedIntent* in = m_follow[i];
        const double offsetS = m_offsetS[i];
        const double offsetV = m_offsetV[i];
        for (uint32_t k = 0; k < steps; ++k)
        {
            // SnapOne at the clock's step step0 + k + 1, the Intent's table read by step number.
            Snap& f = m_future[static_cast<size_t>(k) * h + r];
            double s;
            double v;
            f.a = in->AtStep(static_cast<int64_t>(step0 + k + 1), dt, s, v, f.lane);
            const double tau = m_futureTime[k] - m_t0;
            f.s = s + offsetS + offsetV * tau;
            f.v = std::max(0.0, v + offsetV);
        }
    }
}

void
IntentV2xPredictor::SnapOne(const ReceivedIntent* in, uint32_t i, double t, Snap& out) const
{
    double s;
    double v;
    out.a = in->At(t, s, v, out.lane);
    const double tau = t - m_t0;
    out.s = s + m_offsetS[i] + m_offsetV[i] * tau;
    out.v = std::max(0.0, v + m_offsetV[i]);
}

void
IntentV2xPredictor::SnapKinematics(uint32_t k)
{
    const double t = m_window.GetTime();
    const auto h = static_cast<uint32_t>(m_heard.size());
    const bool tabulated = k < m_futureTime.size() && m_futureTime[k] == t;
    for (uint32_t r = 0; r < h; ++r)
    {
        const uint32_t i = m_heard[r];
        Snap f;
        if (tabulated)
        {
            f = m_future[static_cast<size_t>(k) * h + r];
        }
        else
        {
            SnapOne(m_follow[i], i, t, f); // a clock off the step grid: computed here
        }
        m_snapLane[i] = f.lane;
        // SetKinematics wraps the position onto the road.
        m_window.SetKinematics(i, f.s, f.v, f.a);
    }
    m_window.SortLanes();
}

void
IntentV2xPredictor::SnapLanes(const std::vector<uint32_t>& heard)
{
    for (uint32_t i : heard)
    {
        if (m_laneBase + m_snapLane[i] == m_window.GetGlobalLane(i))
        {
            continue;
        }
        // An Intent's lane change was planned on what its sender knew then; a driver does not
        // change into a gap that is not there, so it waits until the traffic's own safety
        // criterion holds in the ego's view.
        if (MobilModel::Evaluate(m_window, m_stepper, i, m_snapLane[i]).safe)
        {
            m_window.MoveToLane(i, m_snapLane[i]);
        }
    }
}

void
IntentV2xPredictor::Predict(const TrafficState& world,
                            uint32_t ego,
                            double horizon,
                            PredictedScene& scene)
{
    Forecast(world, ego, horizon, scene, false);
    if (m_ageObserver)
    {
        for (const ReceivedIntent* in : m_follow)
        {
            if (in)
            {
                m_ageObserver(world.GetTime() - in->GetTimestamp());
            }
        }
    }
}

void
IntentV2xPredictor::Forecast(const TrafficState& world,
                             uint32_t ego,
                             double horizon,
                             PredictedScene& scene,
                             bool egoOnly,
                             uint32_t ahead)
{
    // Same settings as the traffic now (a controller may have changed them since).
    m_stepper.SetConfig(m_source->GetConfig());
    const RoadGeometry& road = world.GetRoad();
    const double dt = m_stepper.GetConfig().timeStep;
    const auto steps = static_cast<uint32_t>(std::lround(horizon / dt));
    const uint32_t egoId = world.GetId(ego);
    const auto& types = world.GetTypes();
    Select(world, ego);
    if (ahead > 0)
    {
        KeepNearestAhead(ahead, road.GetLanesPerDirection());
    }

    // The ego as it knows itself (copied: parameters, phase, profile, directed lane, clock),
    // then the others in identifier order with their class's default parameters.
    m_egoOnly.assign(1, ego);
    m_window.CopyWindow(world, m_egoOnly, road);
    m_order.clear();
    for (uint32_t k = 0; k < m_candidates.size(); ++k)
    {
        if (m_candidates[k].keep)
        {
            m_order.push_back(k);
        }
    }
    std::sort(m_order.begin(), m_order.end(), [this](uint32_t x, uint32_t y) {
        return m_candidates[x].id < m_candidates[y].id;
    });
    m_follow.assign(1, nullptr);
    m_offsetS.assign(1, 0.0);
    m_offsetV.assign(1, 0.0);
    m_heard.clear();
    m_laneBase = road.GlobalLane(world.GetDirection(ego), 0);
    m_t0 = world.GetTime();
    m_lastHeard = 0;
    m_lastSensedOnly = 0;
    for (uint32_t k : m_order)
    {
        const Candidate& c = m_candidates[k];
        TrafficState::VehicleInit init;
        init.id = c.id;
        init.type = c.type;
        init.desiredSpeed = types[c.type].desiredSpeed;
        init.direction = world.GetDirection(ego);
        init.lane = c.lane;
        init.position = c.s;
        init.speed = c.v;
        const uint32_t i = m_window.Add(init);
        // Nobody but the ego is driven by the model: the others follow an Intent or keep
        // their speed and lane.
        m_window.SetFrozen(i, true);
        m_window.SetKinematics(i, c.s, c.v, c.a);
        m_follow.push_back(c.intent);
        m_offsetS.push_back(c.ds);
        m_offsetV.push_back(c.dv);
        if (c.intent)
        {
            m_heard.push_back(i);
            ++m_lastHeard;
        }
        else
        {
            ++m_lastSensedOnly;
        }
    }
    m_window.SortLanes();

    scene.Reset(road, egoId, world.GetTime(), dt, GetName());
    const uint32_t n = m_window.GetN();
    m_snapLane.assign(n, 0);
    // The heard vehicles are put where their Intents say after every step: the stepper moves
    // the others only.
    m_placed.assign(n, 0);
    m_heardBelow.clear();
    m_heardAbove.clear();
    for (uint32_t i : m_heard)
    {
        m_placed[i] = 1;
        // The lane changes of a step go in identifier order around the ego's decision.
        (m_window.GetId(i) < egoId ? m_heardBelow : m_heardAbove).push_back(i);
    }
    // The window's ego is its vehicle 0 (CopyWindow of {ego}).
    scene.AddWindow(m_window, egoOnly ? 0 : NO_VEHICLE);
    Tabulate(m_window.GetStep(), steps);
    for (uint32_t step = 0; step < steps; ++step)
    {
        // The world's order within a step: everyone moves; then the lane-change decisions in
        // identifier order, each seeing the lanes as changed by the lower identifiers.
        // (SnapKinematics restores the lane order once the heard vehicles are in place.)
        m_stepper.MoveExcept(m_window, m_placed);
        SnapKinematics(step);
        SnapLanes(m_heardBelow);
        m_stepper.Decide(m_window);
        SnapLanes(m_heardAbove);
        scene.AppendWindow(m_window);
    }
}

void
IntentV2xPredictor::SampleEgo(const PredictedScene& scene,
                              double horizon,
                              double pointInterval,
                              std::vector<MscmTrajectoryPoint>& out)
{
    if (!(pointInterval > 0.0) || !(horizon >= 0.0))
    {
        throw std::invalid_argument(
            "IntentV2xPredictor: the point interval must be > 0 s and the horizon >= 0 s");
    }
    out.clear();
    const uint32_t k = scene.Find(scene.GetEgo());
    if (k == 0xffffffffu)
    {
        return;
    }
    const Trajectory& tr = scene.GetTrajectory(k);
    const auto points = static_cast<uint32_t>(std::floor(horizon / pointInterval + 1e-9));
    for (uint32_t j = 0; j <= points; ++j)
    {
        const double t = scene.GetStartTime() + j * pointInterval;
        const TrajectoryPoint p = tr.At(t);
        MscmTrajectoryPoint q;
        q.t = t;
        q.s = p.s;
        q.lane = static_cast<uint8_t>(p.lane);
        q.v = p.v;
        out.push_back(q);
    }
}

void
IntentV2xPredictor::Plan(const TrafficState& world,
                         uint32_t ego,
                         double horizon,
                         double pointInterval,
                         std::vector<MscmTrajectoryPoint>& out,
                         uint32_t ahead)
{
    // The same forecast, recording the ego's trajectory alone (the only one sampled).
    Forecast(world, ego, horizon, m_planScene, true, ahead);
    SampleEgo(m_planScene, horizon, pointInterval, out);
}

} // namespace ns3
