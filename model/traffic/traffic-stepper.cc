/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "traffic-stepper.h"

#include "idm-model.h"

#include "ns3/abort.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace ns3
{

namespace
{
/// Gap that stands for "no leader": the interaction term vanishes to machine precision.
constexpr double FREE_GAP = 1e12;
} // namespace

TrafficStepper::TrafficStepper()
{
    SetConfig(Config());
}

TrafficStepper::TrafficStepper(const Config& config)
{
    SetConfig(config);
}

std::string
TrafficStepper::Check(const Config& config)
{
    if (!(config.timeStep > 0.0) || !std::isfinite(config.timeStep))
    {
        return "the time step (TimeStep) must be > 0 s";
    }
    if (!(config.laneChangeInterval > 0.0) || !std::isfinite(config.laneChangeInterval))
    {
        return "the lane-change interval (LaneChangeInterval) must be > 0 s";
    }
    if (!(config.criticalSpeed >= 0.0))
    {
        return "the critical speed (CriticalSpeed) must be >= 0 m/s";
    }
    if (!(config.mandatoryDistance >= 0.0))
    {
        return "the mandatory-merge distance (MandatoryDistance) must be >= 0 m";
    }
    if (!(config.mandatorySafeDeceleration > 0.0))
    {
        return "the mandatory-merge safe deceleration (MandatorySafeDeceleration) must be > 0";
    }
    return "";
}

void
TrafficStepper::SetConfig(const Config& config)
{
    const std::string error = Check(config);
    NS_ABORT_MSG_IF(!error.empty(), "TrafficStepper: " << error);
    m_config = config;
    m_decisionSteps = std::max<uint32_t>(
        1,
        static_cast<uint32_t>(std::lround(config.laneChangeInterval / config.timeStep)));
}

bool
TrafficStepper::GetFirstOverlap(uint64_t& step, uint32_t& rear, uint32_t& front) const
{
    step = m_firstStep;
    rear = m_firstRear;
    front = m_firstFront;
    return m_hasFirst;
}

void
TrafficStepper::NoteOverlap(const TrafficState& st, uint32_t rear, uint32_t front)
{
    ++m_overlaps;
    if (!m_hasFirst)
    {
        m_hasFirst = true;
        m_firstStep = st.m_step;
        m_firstRear = st.m_id[rear];
        m_firstFront = st.m_id[front];
    }
}

uint32_t
TrafficStepper::CountLaneOverlaps(const TrafficState& st)
{
    uint32_t count = 0;
    for (uint32_t gl = 0; gl < st.m_order.size(); ++gl)
    {
        const auto& lane = st.m_order[gl];
        const size_t m = lane.size();
        for (size_t r = 0; r < m; ++r)
        {
            if (r + 1 == m && !(st.m_road.IsPeriodic() && m > 1))
            {
                break;
            }
            count += st.Gap(lane[r], lane[(r + 1) % m]) <= 0.0;
        }
    }
    return count;
}

void
TrafficStepper::ResetCrossings()
{
    std::fill(m_crossings.begin(), m_crossings.end(), 0);
}

double
TrafficStepper::IdmAcceleration(const TrafficState& st, uint32_t i, uint32_t leader) const
{
    double gap = FREE_GAP;
    double dv = 0.0;
    if (leader != TrafficState::NONE)
    {
        gap = st.Gap(i, leader);
        dv = st.m_v[i] - st.m_v[leader];
    }
    return IdmModel::Acceleration(st.m_v[i],
                                  gap,
                                  dv,
                                  st.m_v0[i],
                                  st.m_T[i],
                                  st.m_a[i],
                                  st.m_b[i],
                                  st.m_s0[i],
                                  st.GetParams(i).exponent);
}

double
TrafficStepper::Acceleration(const TrafficState& st,
                             uint32_t i,
                             uint32_t globalLane,
                             uint32_t leader,
                             uint32_t exclude) const
{
    double acc = IdmAcceleration(st, i, leader);
    uint32_t lanes = st.m_road.GetLanesPerDirection();
    if (m_config.keepRightRule && globalLane % lanes + 1 < lanes)
    {
        uint32_t ll =
            st.LeaderAt(globalLane + 1, st.m_s[i], exclude == TrafficState::NONE ? i : exclude);
        if (ll != TrafficState::NONE && ll != i && st.m_v[ll] > m_config.criticalSpeed &&
            st.m_v[i] > st.m_v[ll])
        {
            // Do not pass a slower vehicle on the right: follow it as if it were ahead in the
            // own lane, but never brake harder than comfortably for it.
            double accLeft = std::max(IdmAcceleration(st, i, ll), -st.m_b[i]);
            acc = std::min(acc, accLeft);
        }
    }
    return acc;
}

bool
TrafficStepper::IsDecisionDue(const TrafficState& st, uint32_t i) const
{
    return (st.m_step + st.m_phase[i]) % m_decisionSteps == 0;
}

void
TrafficStepper::Step(TrafficState& st)
{
    Move(st);
    Decide(st);
}

void
TrafficStepper::Move(TrafficState& st, bool sortLanes)
{
    DoMove(st, sortLanes, nullptr);
}

void
TrafficStepper::MoveExcept(TrafficState& st, const std::vector<uint8_t>& placed)
{
    NS_ABORT_MSG_IF(placed.size() < st.GetN(), "TrafficStepper::MoveExcept: placed too short");
    DoMove(st, false, &placed);
}

void
TrafficStepper::DoMove(TrafficState& st, bool sortLanes, const std::vector<uint8_t>* placed)
{
    const uint32_t n = st.GetN();
    const RoadGeometry& road = st.m_road;
    const uint32_t lanes = road.GetLanesPerDirection();
    const bool periodic = road.IsPeriodic();
    const double dt = m_config.timeStep;
    m_changes.clear();
    if (m_crossings.size() < road.GetTotalLanes())
    {
        m_crossings.resize(road.GetTotalLanes(), 0);
    }
    m_gap.resize(n);
    m_dv.resize(n);
    m_gapLeft.resize(n);
    m_dvLeft.resize(n);
    m_useLeft.resize(n);
    m_leader.resize(n);

    // 1. Gather the gaps to the own-lane leader and, for the keep-right rule, to the leader
    // in the lane to the left: one sweep per lane pair, so O(1) per vehicle.
    // (Vehicles the caller places: no leader; the others the same leaders as the sweep finds,
    // from their rank and a search of the left lane, both on the sorted lane lists.)
    if (placed)
    {
        const std::vector<uint8_t>& skip = *placed;
        for (uint32_t i = 0; i < n; ++i)
        {
            m_leader[i] = TrafficState::NONE;
            m_gap[i] = FREE_GAP;
            m_dv[i] = 0.0;
            m_useLeft[i] = 0.0;
            m_gapLeft[i] = FREE_GAP;
            m_dvLeft[i] = 0.0;
            if (skip[i])
            {
                continue;
            }
            const uint32_t gl = st.m_lane[i];
            const uint32_t l = st.Leader(i);
            m_leader[i] = l;
            if (l != TrafficState::NONE)
            {
                m_gap[i] = st.Gap(i, l);
                m_dv[i] = st.m_v[i] - st.m_v[l];
            }
            if (!m_config.keepRightRule || gl % lanes + 1 >= lanes)
            {
                continue;
            }
            const auto& left = st.m_order[gl + 1];
            const size_t j = st.FirstAhead(gl + 1, st.m_s[i]);
            const uint32_t ll = j < left.size()
                                    ? left[j]
                                    : ((periodic && !left.empty()) ? left[0] : TrafficState::NONE);
            if (ll != TrafficState::NONE && st.m_v[ll] > m_config.criticalSpeed &&
                st.m_v[i] > st.m_v[ll])
            {
                m_useLeft[i] = 1.0;
                m_gapLeft[i] = st.Gap(i, ll);
                m_dvLeft[i] = st.m_v[i] - st.m_v[ll];
            }
        }
    }
    for (uint32_t gl = 0; !placed && gl < road.GetTotalLanes(); ++gl)
    {
        const auto& lane = st.m_order[gl];
        const size_t m = lane.size();
        for (size_t r = 0; r < m; ++r)
        {
            uint32_t i = lane[r];
            uint32_t l =
                r + 1 < m ? lane[r + 1] : ((periodic && m > 1) ? lane[0] : TrafficState::NONE);
            m_leader[i] = l;
            if (l == TrafficState::NONE)
            {
                m_gap[i] = FREE_GAP;
                m_dv[i] = 0.0;
            }
            else
            {
                m_gap[i] = st.Gap(i, l);
                m_dv[i] = st.m_v[i] - st.m_v[l];
            }
            m_useLeft[i] = 0.0;
            m_gapLeft[i] = FREE_GAP;
            m_dvLeft[i] = 0.0;
        }
        if (!m_config.keepRightRule || gl % lanes + 1 >= lanes)
        {
            continue;
        }
        const auto& left = st.m_order[gl + 1];
        const size_t ml = left.size();
        size_t j = 0;
        for (size_t r = 0; r < m; ++r)
        {
            uint32_t i = lane[r];
            double si = st.m_s[i];
            while (j < ml && st.m_s[left[j]] <= si)
            {
                ++j;
            }
            uint32_t ll = j < ml ? left[j] : ((periodic && ml > 0) ? left[0] : TrafficState::NONE);
            if (ll != TrafficState::NONE && st.m_v[ll] > m_config.criticalSpeed &&
                st.m_v[i] > st.m_v[ll])
            {
                m_useLeft[i] = 1.0;
                m_gapLeft[i] = st.Gap(i, ll);
                m_dvLeft[i] = st.m_v[i] - st.m_v[ll];
            }
        }
    }

    // 2. IDM and the keep-right rule over whole arrays (Eigen vectorises these expressions).
    using Arr = Eigen::Map<Eigen::ArrayXd>;
    Arr v(st.m_v.data(), n);
    Arr s(st.m_s.data(), n);
    Arr acc(st.m_acc.data(), n);
    Arr v0(st.m_v0.data(), n);
    Arr T(st.m_T.data(), n);
    Arr a(st.m_a.data(), n);
    Arr b(st.m_b.data(), n);
    Arr s0(st.m_s0.data(), n);
    Arr gap(m_gap.data(), n);
    Arr dv(m_dv.data(), n);
    Arr gapL(m_gapLeft.data(), n);
    Arr dvL(m_dvLeft.data(), n);
    Arr useL(m_useLeft.data(), n);
    m_free.resize(n);
    m_root.resize(n);
    Arr freeAcc(m_free.data(), n);
    Arr twoSqrtAb(m_root.data(), n);
    // Expressions evaluated straight into the arrays: no temporary, no allocation.
    freeAcc = a * (1.0 - (v / v0).square().square());
    twoSqrtAb = 2.0 * (a * b).sqrt();
    acc = freeAcc - a * ((s0 + (v * T + v * dv / twoSqrtAb).max(0.0)) / gap.max(1e-3)).square();
    acc =
        (useL > 0.5)
            .select(
                acc.min(
                    (freeAcc -
                     a * ((s0 + (v * T + v * dvL / twoSqrtAb).max(0.0)) / gapL.max(1e-3)).square())
                        .max(-b)),
                acc);

    // 3. What overrides the driver: obstacles, frozen edge vehicles, non-standard exponents,
    // imposed profiles (which never brake less than the car-following model asks).
    const double now = st.m_time;
    for (uint32_t i = 0; i < n; ++i)
    {
        if (placed && (*placed)[i])
        {
            continue;
        }
        const VehicleParams& p = st.m_types[st.m_type[i]];
        if (p.IsObstacle())
        {
            acc[i] = 0.0;
            v[i] = 0.0;
            continue;
        }
        if (p.exponent != 4.0)
        {
            acc[i] = Acceleration(st, i, st.m_lane[i], st.Leader(i), TrafficState::NONE);
        }
        if (st.m_frozen[i])
        {
            // Constant speed, unless the model asks for more than comfortable braking (a
            // vehicle changed lanes in front of it): the window's edge never drives into it.
            acc[i] = (m_config.frozenBrake && acc[i] < -st.m_b[i]) ? acc[i] : 0.0;
            continue;
        }
        const AccelerationProfile& prof = st.m_profile[i];
        if (prof.IsActiveAt(now))
        {
            acc[i] = std::min(acc[i], prof.At(now));
        }
    }

    // 4. Ballistic update with non-negative speed (Treiber & Kanagaraj 2015).
    m_sOld.assign(st.m_s.begin(), st.m_s.end());
    {
        m_vNew.resize(n);
        Arr vNew(m_vNew.data(), n);
        vNew = v + acc * dt;
        s +=
            (vNew < 0.0).select(-(v * v) / (2.0 * acc.min(-1e-12)), v * dt + 0.5 * acc * (dt * dt));
        v = vNew.max(0.0);
    }
    // The safety invariant: each vehicle's gap to the leader it had before the step, moved
    // by both displacements, must stay positive. Unlike the gap after the sort this also
    // sees a vehicle that drove through its leader, which SortLanes would silently reorder.
    for (uint32_t i = 0; i < n; ++i)
    {
        // (MoveExcept: a placed vehicle has no leader here, and one that leads is not where
        // the caller will put it: overlaps with placed vehicles are the caller's to check.)
        const uint32_t l = m_leader[i];
        if (l != TrafficState::NONE && l != i && !(placed && (*placed)[l]) &&
            m_gap[i] + (st.m_s[l] - m_sOld[l]) - (st.m_s[i] - m_sOld[i]) <= 0.0)
        {
            NoteOverlap(st, i, l);
        }
    }
    if (periodic)
    {
        const double L = road.GetLength();
        for (uint32_t i = 0; i < n; ++i)
        {
            if (st.m_s[i] >= L && !(placed && (*placed)[i]))
            {
                st.m_s[i] -= L;
                ++m_crossings[st.m_lane[i]];
            }
        }
    }
    ++st.m_step;
    st.m_time = static_cast<double>(st.m_step) * dt;
    if (sortLanes)
    {
        st.SortLanes();
    }
}

void
TrafficStepper::Decide(TrafficState& st)
{
    // 5. Lane changes, then release the profiles that ended.
    const uint32_t n = st.GetN();
    ChangeLanes(st);
    for (uint32_t i = 0; i < n; ++i)
    {
        AccelerationProfile& prof = st.m_profile[i];
        if (prof.active && prof.HasEndedAt(st.m_time))
        {
            prof.active = false;
        }
    }
}

void
TrafficStepper::CheckInsertion(const TrafficState& st, uint32_t i)
{
    // The other half of the invariant: a vehicle that changed lanes does not overlap its new
    // leader or follower (MOBIL requires positive gaps; this checks that it held).
    const uint32_t l = st.Leader(i);
    const uint32_t f = st.Follower(i);
    if (l != TrafficState::NONE && l != i && st.Gap(i, l) <= 0.0)
    {
        NoteOverlap(st, i, l);
    }
    if (f != TrafficState::NONE && f != i && st.Gap(f, i) <= 0.0)
    {
        NoteOverlap(st, f, i);
    }
}

void
TrafficStepper::ChangeLanes(TrafficState& st)
{
    const uint32_t n = st.GetN();
    const uint32_t lanes = st.m_road.GetLanesPerDirection();
    for (uint32_t i = 0; i < n; ++i)
    {
        const VehicleParams& p = st.m_types[st.m_type[i]];
        if (p.IsObstacle() || st.m_frozen[i] || st.m_profile[i].IsActiveAt(st.m_time))
        {
            continue;
        }
        uint32_t lane = st.GetLane(i);
        int32_t directed = st.m_directed[i];
        if (directed >= 0 && static_cast<uint32_t>(directed) != lane &&
            (static_cast<uint32_t>(directed) == lane + 1 ||
             directed + 1 == static_cast<int32_t>(lane)))
        {
            MobilModel::Evaluation e = MobilModel::Evaluate(st, *this, i, directed);
            if (e.allowed && e.safe && e.IsBeneficial(m_config.directedBenefit))
            {
                st.MoveToLane(i, directed);
                m_changes.push_back({i, lane, static_cast<uint32_t>(directed), true});
                CheckInsertion(st, i);
                continue;
            }
        }
        if (!IsDecisionDue(st, i))
        {
            continue;
        }
        double best = 0.0;
        int32_t target = -1;
        for (int32_t d : {+1, -1})
        {
            int32_t cand = static_cast<int32_t>(lane) + d;
            if (cand < 0 || cand >= static_cast<int32_t>(lanes) || cand == directed)
            {
                continue;
            }
            MobilModel::Evaluation e = MobilModel::Evaluate(st, *this, i, cand);
            if (e.allowed && e.safe && e.incentive > best)
            {
                best = e.incentive;
                target = cand;
            }
        }
        if (target >= 0)
        {
            st.MoveToLane(i, target);
            m_changes.push_back({i, lane, static_cast<uint32_t>(target), false});
            CheckInsertion(st, i);
        }
    }
}

} // namespace ns3
