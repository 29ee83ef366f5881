/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/constant-position-mobility-model.h"
#include "ns3/double.h"
#include "ns3/highway-wifi-channel.h"
#include "ns3/highway-wifi-helper.h"
#include "ns3/log-normal-shadowing-loss-model.h"
#include "ns3/node-container.h"
#include "ns3/packet-socket-address.h"
#include "ns3/packet-socket-factory.h"
#include "ns3/packet-socket-helper.h"
#include "ns3/packet.h"
#include "ns3/periodic-image-mobility-model.h"
#include "ns3/periodic-propagation-loss-model.h"
#include "ns3/pointer.h"
#include "ns3/propagation-loss-model.h"
#include "ns3/rng-seed-manager.h"
#include "ns3/simulator.h"
#include "ns3/socket.h"
#include "ns3/test.h"
#include "ns3/wifi-net-device.h"
#include "ns3/winner-b1-propagation-loss-model.h"

#include <cmath>
#include <string>
#include <vector>

using namespace ns3;

namespace
{

/// \return a ConstantPosition mobility model at p
Ptr<MobilityModel>
At(const Vector& p)
{
    Ptr<ConstantPositionMobilityModel> m = CreateObject<ConstantPositionMobilityModel>();
    m->SetPosition(p);
    return m;
}

/**
 * \brief WINNER+ B1 LOS written out independently of the model, for the closed-form checks.
 * \param d distance [m]
 * \param fcGhz carrier [GHz]
 * \param h effective height of both antennas [m]
 * \return the loss [dB]
 */
double
WinnerReference(double d, double fcGhz, double h)
{
    d = std::max(d, 3.0);
    const double dbp = 4.0 * h * h * fcGhz * 1e9 / 3e8;
    const double pl =
        d < dbp ? 22.7 * std::log10(d) + 27.0 + 20.0 * std::log10(fcGhz)
                : 40.0 * std::log10(d) + 7.56 - 34.6 * std::log10(h) + 2.7 * std::log10(fcGhz);
    const double fs = 20.0 * std::log10(d) + 46.4 + 20.0 * std::log10(fcGhz / 5.0);
    return std::max(pl, fs);
}

/// \return a periodic loss with WINNER+ B1 (helper's defaults) and an optional fading part
Ptr<PeriodicPropagationLossModel>
PeriodicWinner(Ptr<PropagationLossModel> fading = nullptr, double length = 5000.0)
{
    Ptr<PeriodicPropagationLossModel> loss = CreateObject<PeriodicPropagationLossModel>();
    loss->SetAttribute("RoadLength", DoubleValue(length));
    loss->SetAttribute("Deterministic", PointerValue(CreateObject<WinnerB1PropagationLossModel>()));
    if (fading)
    {
        loss->SetAttribute("Fading", PointerValue(fading));
    }
    return loss;
}

/// \return the sample mean and standard deviation of values
std::pair<double, double>
MeanStd(const std::vector<double>& v)
{
    double sum = 0.0;
    for (double x : v)
    {
        sum += x;
    }
    const double mean = sum / v.size();
    double ss = 0.0;
    for (double x : v)
    {
        ss += (x - mean) * (x - mean);
    }
    return {mean, std::sqrt(ss / (v.size() - 1))};
}

/// \return the sample correlation of two series of equal length
double
Correlation(const std::vector<double>& a, const std::vector<double>& b)
{
    const auto [ma, sa] = MeanStd(a);
    const auto [mb, sb] = MeanStd(b);
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        s += (a[i] - ma) * (b[i] - mb);
    }
    return s / (a.size() - 1) / (sa * sb);
}

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief WINNER+ B1: closed-form values, the breakpoint, the free-space floor, the minimum
 * distance, monotony, and the ranges TR 36.885's parameters give (manual, Highway propagation).
 */
class WinnerB1TestCase : public TestCase
{
  public:
    WinnerB1TestCase()
        : TestCase("WINNER+ B1 LOS: closed form on both sides of d_BP, free-space floor, "
                   "monotone, -82 dBm at ~240 m and -101 dBm at ~720 m with 23 dBm")
    {
    }

  private:
    void DoRun() override
    {
        Ptr<WinnerB1PropagationLossModel> m = CreateObject<WinnerB1PropagationLossModel>();
        // 1.5 m antennas, 0.5 m environment: h' = 1 m, d_BP = 4 fc / c = 78.67 m at 5.9 GHz.
        NS_TEST_ASSERT_MSG_EQ_TOL(m->GetBreakpointDistance(), 4.0 * 5.9e9 / 3e8, 1e-9, "d_BP");
        // Values computed by hand (python, the formulas of TR 36.885 / WINNER+ B1) and by the
        // reference function above.
        const std::vector<std::pair<double, double>> byHand = {
            {10.0, 67.8376},  // free space (the near branch is 65.12)
            {50.0, 81.8170},  // free space (near branch 80.98)
            {100.0, 89.6413}, // far branch (free space 87.84)
            {240.0, 104.8498},
            {720.0, 123.9346},
            {1000.0, 129.6413},
        };
        for (const auto& [d, loss] : byHand)
        {
            NS_TEST_EXPECT_MSG_EQ_TOL(m->GetLoss(d), loss, 1e-4, "loss at " << d << " m");
            NS_TEST_EXPECT_MSG_EQ_TOL(m->GetLoss(d),
                                      WinnerReference(d, 5.9, 1.0),
                                      1e-9,
                                      "loss at " << d << " m differs from the reference");
        }
        // The free-space floor: exactly free space below ~81 m, above it beyond.
        for (double d : {3.0, 10.0, 40.0, 78.0, 79.0, 81.0})
        {
            NS_TEST_EXPECT_MSG_EQ_TOL(m->GetLoss(d),
                                      m->GetFreeSpaceLoss(d),
                                      1e-12,
                                      "free space should apply at " << d << " m");
        }
        for (double d : {82.0, 150.0, 600.0})
        {
            NS_TEST_EXPECT_MSG_GT(m->GetLoss(d) - m->GetFreeSpaceLoss(d),
                                  1e-3,
                                  "the far branch should apply at " << d << " m");
        }
        // WINNER's free space is the Friis loss within 0.03 dB.
        NS_TEST_EXPECT_MSG_EQ_TOL(m->GetFreeSpaceLoss(100.0),
                                  20.0 * std::log10(4.0 * M_PI * 100.0 * 5.9e9 / 299792458.0),
                                  0.03,
                                  "free space");
        // Below MinDistance (3 m) the loss at 3 m.
        NS_TEST_EXPECT_MSG_EQ(m->GetLoss(0.0), m->GetLoss(3.0), "MinDistance");
        NS_TEST_EXPECT_MSG_EQ(m->GetLoss(1.0), m->GetLoss(3.0), "MinDistance");

        // The near branch, where it is above free space: h' = 1.5 m (EnvironmentHeight 0),
        // d_BP = 177 m; at 150 m 22.7 log10(150) + 27 + 20 log10(5.9).
        Ptr<WinnerB1PropagationLossModel> high = CreateObject<WinnerB1PropagationLossModel>();
        high->SetAttribute("EnvironmentHeight", DoubleValue(0.0));
        NS_TEST_ASSERT_MSG_EQ_TOL(high->GetBreakpointDistance(), 177.0, 1e-9, "d_BP, h' 1.5");
        NS_TEST_EXPECT_MSG_EQ_TOL(high->GetLoss(150.0),
                                  22.7 * std::log10(150.0) + 27.0 + 20.0 * std::log10(5.9),
                                  1e-9,
                                  "near branch at 150 m");
        NS_TEST_EXPECT_MSG_EQ_TOL(high->GetLoss(300.0),
                                  WinnerReference(300.0, 5.9, 1.5),
                                  1e-9,
                                  "far branch at 300 m, h' 1.5");
        // At d_BP the far branch starts 0.02 dB above the near one (the model as WINNER writes
        // it); with the default heights free space covers the breakpoint and the loss is
        // continuous.
        const double jump = high->GetLoss(177.0 + 1e-9) - high->GetLoss(177.0 - 1e-9);
        NS_TEST_EXPECT_MSG_GT(jump, 0.015, "jump at d_BP (h' 1.5)");
        NS_TEST_EXPECT_MSG_LT(jump, 0.025, "jump at d_BP (h' 1.5)");
        const double dbp = m->GetBreakpointDistance();
        NS_TEST_EXPECT_MSG_EQ_TOL(m->GetLoss(dbp + 1e-9),
                                  m->GetLoss(dbp - 1e-9),
                                  1e-6,
                                  "continuous at d_BP with the default heights");

        // 5.89 GHz instead of 5.9: 0.002 dB on the far branch, 0.015 dB in free space.
        Ptr<WinnerB1PropagationLossModel> f589 = CreateObject<WinnerB1PropagationLossModel>();
        f589->SetAttribute("Frequency", DoubleValue(5.89e9));
        for (double d : {100.0, 240.0, 720.0, 2000.0})
        {
            NS_TEST_EXPECT_MSG_LT(std::abs(m->GetLoss(d) - f589->GetLoss(d)),
                                  0.0021,
                                  "5.89 vs 5.9 GHz at " << d << " m");
        }
        NS_TEST_EXPECT_MSG_LT(std::abs(m->GetLoss(50.0) - f589->GetLoss(50.0)),
                              0.015,
                              "5.89 vs 5.9 GHz at 50 m");

        // Received power never increases with distance (GetRange bisects it).
        for (Ptr<WinnerB1PropagationLossModel> model : {m, high, f589})
        {
            double previous = INFINITY;
            for (double d = 0.0; d <= 3000.0; d += 0.125)
            {
                const double p = 23.0 - model->GetLoss(d);
                NS_TEST_ASSERT_MSG_LT_OR_EQ(p, previous, "power increases at " << d << " m");
                previous = p;
            }
        }

        // Through the ns-3 interface: antennas AntennaHeight above the node's z, horizontal
        // distance, on the periodic road and across its seam.
        Ptr<PeriodicPropagationLossModel> loss = PeriodicWinner();
        NS_TEST_EXPECT_MSG_EQ_TOL(
            m->CalcRxPower(23.0, At(Vector(0.0, 0.0, 0.0)), At(Vector(240.0, 0.0, 0.0))),
            23.0 - 104.8498,
            1e-4,
            "CalcRxPower at 240 m");
        NS_TEST_EXPECT_MSG_EQ_TOL(
            loss->CalcRxPower(23.0, At(Vector(4900.0, 1.75, 0.0)), At(Vector(140.0, 1.75, 0.0))),
            23.0 - m->GetLoss(240.0),
            1e-9,
            "240 m across the seam");
        NS_TEST_EXPECT_MSG_EQ_TOL(loss->GetDeterministicRxPower(23.0, 720.0),
                                  23.0 - 123.9346,
                                  1e-4,
                                  "deterministic query at 720 m");
        // With 23 dBm: -82 dBm at about 240 m, -101 dBm at about 720 m (manual, Highway
        // propagation).
        const double r82 = loss->GetRange(23.0, -82.0, 0.0, 0.0);
        const double r101 = loss->GetRange(23.0, -101.0, 0.0, 0.0);
        NS_TEST_EXPECT_MSG_EQ_TOL(r82, 242.08, 0.01, "range at -82 dBm");
        NS_TEST_EXPECT_MSG_EQ_TOL(r101, 722.72, 0.01, "range at -101 dBm");
        NS_TEST_EXPECT_MSG_GT_OR_EQ(loss->GetDeterministicRxPower(23.0, r82 - 1e-6),
                                    -82.0,
                                    "inside the range");
        NS_TEST_EXPECT_MSG_LT(loss->GetDeterministicRxPower(23.0, r82), -82.0, "at the range");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Independent shadowing: N(0, sigma) per call, from its own stream.
 */
class ShadowingIndependentTestCase : public TestCase
{
  public:
    ShadowingIndependentTestCase()
        : TestCase("Log-normal shadowing, independent: sample mean and deviation of 20000 draws, "
                   "no memory, same stream gives the same draws")
    {
    }

  private:
    void DoRun() override
    {
        const uint32_t n = 20000;
        const double sigma = 3.0;
        Ptr<LogNormalShadowingLossModel> s = CreateObject<LogNormalShadowingLossModel>();
        s->AssignStreams(11);
        Ptr<MobilityModel> a = At(Vector(0.0, 0.0, 0.0));
        Ptr<MobilityModel> b = At(Vector(100.0, 0.0, 0.0));
        std::vector<double> draws;
        for (uint32_t i = 0; i < n; ++i)
        {
            draws.push_back(s->CalcRxPower(-80.0, a, b) + 80.0);
        }
        const auto [mean, sd] = MeanStd(draws);
        // Standard errors sigma / sqrt(n) = 0.021 and sigma / sqrt(2 n) = 0.015: 4 of each.
        NS_TEST_EXPECT_MSG_EQ_TOL(mean, 0.0, 4.0 * sigma / std::sqrt(n), "mean");
        NS_TEST_EXPECT_MSG_EQ_TOL(sd, sigma, 4.0 * sigma / std::sqrt(2.0 * n), "deviation");
        std::vector<double> lagged(draws.begin() + 1, draws.end());
        std::vector<double> first(draws.begin(), draws.end() - 1);
        NS_TEST_EXPECT_MSG_LT(std::abs(Correlation(first, lagged)),
                              4.0 / std::sqrt(n),
                              "successive draws should be independent");
        uint32_t beyond = 0;
        for (double x : draws)
        {
            beyond += std::abs(x) > 2.0 * sigma;
        }
        // P(|Z| > 2) = 0.0455; binomial standard error 0.0015.
        NS_TEST_EXPECT_MSG_EQ_TOL(beyond / double(n), 0.0455, 0.006, "normal tails");
        NS_TEST_EXPECT_MSG_EQ(s->GetLinkCount(), 0u, "no state when independent");

        // The same stream gives the same draws, another stream others.
        Ptr<LogNormalShadowingLossModel> again = CreateObject<LogNormalShadowingLossModel>();
        again->AssignStreams(11);
        Ptr<LogNormalShadowingLossModel> other = CreateObject<LogNormalShadowingLossModel>();
        other->AssignStreams(12);
        uint32_t same = 0;
        for (uint32_t i = 0; i < 100; ++i)
        {
            const double x = again->CalcRxPower(-80.0, a, b) + 80.0;
            NS_TEST_ASSERT_MSG_EQ(x, draws[i], "stream 11, draw " << i);
            same += other->CalcRxPower(-80.0, a, b) + 80.0 == draws[i];
        }
        NS_TEST_EXPECT_MSG_EQ(same, 0u, "stream 12 should differ");

        // Zero deviation: no change.
        Ptr<LogNormalShadowingLossModel> none = CreateObject<LogNormalShadowingLossModel>();
        none->SetAttribute("StandardDeviation", DoubleValue(0.0));
        NS_TEST_EXPECT_MSG_EQ(none->CalcRxPower(-80.0, a, b), -80.0, "sigma 0");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Correlated shadowing: the Gauss-Markov process per link.
 */
class ShadowingCorrelatedTestCase : public TestCase
{
  public:
    ShadowingCorrelatedTestCase()
        : TestCase("Log-normal shadowing, correlated: lag correlation exp(-step over D), variance "
                   "kept, reciprocal, pairs independent, one link across the seam")
    {
    }

  private:
    void DoRun() override
    {
        // The step itself.
        NS_TEST_EXPECT_MSG_EQ(LogNormalShadowingLossModel::Step(2.5, 0.0, 25.0, 3.0, 1.7),
                              2.5,
                              "no distance change, no change");
        NS_TEST_EXPECT_MSG_EQ_TOL(LogNormalShadowingLossModel::Step(2.5, 1e6, 25.0, 3.0, 1.7),
                                  3.0 * 1.7,
                                  1e-12,
                                  "far apart: a fresh draw");
        const double rho = std::exp(-5.0 / 25.0);
        NS_TEST_EXPECT_MSG_EQ_TOL(LogNormalShadowingLossModel::Step(2.5, -5.0, 25.0, 3.0, 1.7),
                                  rho * 2.5 + std::sqrt(1.0 - rho * rho) * 3.0 * 1.7,
                                  1e-12,
                                  "one step of 5 m (either direction)");

        const uint32_t n = 20000;
        const double sigma = 3.0;
        const double step = 5.0;
        Ptr<LogNormalShadowingLossModel> s = CreateObject<LogNormalShadowingLossModel>();
        s->SetAttribute("DecorrelationDistance", DoubleValue(25.0));
        s->AssignStreams(3);
        Ptr<MobilityModel> a = At(Vector(0.0, 0.0, 0.0));
        Ptr<ConstantPositionMobilityModel> b = CreateObject<ConstantPositionMobilityModel>();
        Ptr<ConstantPositionMobilityModel> c = CreateObject<ConstantPositionMobilityModel>();
        std::vector<double> ab;
        std::vector<double> ac;
        bool reciprocal = true;
        for (uint32_t i = 0; i < n; ++i)
        {
            // b moves away and back over 0..500 m in steps of 5 m; c does the same on the
            // other side of a.
            const double d = 10.0 + step * (i % 200 < 100 ? i % 100 : 100 - i % 100);
            b->SetPosition(Vector(d, 0.0, 0.0));
            c->SetPosition(Vector(-d, 3.5, 0.0));
            const double x = s->CalcRxPower(-80.0, a, b) + 80.0;
            reciprocal = reciprocal && s->CalcRxPower(-80.0, b, a) + 80.0 == x;
            ab.push_back(x);
            ac.push_back(s->CalcRxPower(-80.0, a, c) + 80.0);
        }
        NS_TEST_EXPECT_MSG_EQ(reciprocal, true, "a->b and b->a should see the same value");
        NS_TEST_EXPECT_MSG_EQ(s->GetLinkCount(), 2u, "two links");
        const auto [mean, sd] = MeanStd(ab);
        // An AR(1) series with rho = 0.82: about n (1 - rho) / (1 + rho) = 2000 independent
        // values, so a mean within 4 sigma / sqrt(2000) = 0.27 and a deviation within 0.2.
        NS_TEST_EXPECT_MSG_EQ_TOL(mean, 0.0, 0.27, "mean");
        NS_TEST_EXPECT_MSG_EQ_TOL(sd, sigma, 0.2, "deviation stays sigma");
        // Lag-1 correlation: standard error about (1 - rho^2) / sqrt(n) = 0.0023.
        std::vector<double> first(ab.begin(), ab.end() - 1);
        std::vector<double> next(ab.begin() + 1, ab.end());
        NS_TEST_EXPECT_MSG_EQ_TOL(Correlation(first, next), rho, 0.02, "lag-1 correlation");
        // Lag 5 (25 m): exp(-1).
        std::vector<double> first5(ab.begin(), ab.end() - 5);
        std::vector<double> next5(ab.begin() + 5, ab.end());
        NS_TEST_EXPECT_MSG_EQ_TOL(Correlation(first5, next5),
                                  std::exp(-1.0),
                                  0.06,
                                  "lag-5 correlation");
        NS_TEST_EXPECT_MSG_LT(std::abs(Correlation(ab, ac)), 0.1, "different pairs independent");

        // Across the seam, the image of a is the same link as a itself.
        Ptr<LogNormalShadowingLossModel> seam = CreateObject<LogNormalShadowingLossModel>();
        seam->SetAttribute("DecorrelationDistance", DoubleValue(25.0));
        seam->AssignStreams(5);
        Ptr<PeriodicPropagationLossModel> loss = PeriodicWinner(seam);
        Ptr<MobilityModel> p = At(Vector(4990.0, 1.75, 0.0));
        Ptr<MobilityModel> q = At(Vector(30.0, 1.75, 0.0));
        const double pq = loss->CalcRxPower(23.0, p, q);
        NS_TEST_EXPECT_MSG_EQ(loss->CalcRxPower(23.0, q, p), pq, "reciprocal across the seam");
        NS_TEST_EXPECT_MSG_EQ(seam->GetLinkCount(), 1u, "one link across the seam");
        NS_TEST_EXPECT_MSG_LT(std::abs(pq - loss->GetDeterministicRxPower(23.0, 40.0)),
                              5.0 * 3.0,
                              "shadowing around the power of 40 m");
        Ptr<PeriodicImageMobilityModel> image = CreateObject<PeriodicImageMobilityModel>();
        NS_TEST_EXPECT_MSG_EQ(PeriodicImageMobilityModel::SourceOf(image),
                              Ptr<MobilityModel>(image),
                              "an image without a source is itself");
        image->SetSource(q);
        NS_TEST_EXPECT_MSG_EQ(PeriodicImageMobilityModel::SourceOf(image), q, "source");
        NS_TEST_EXPECT_MSG_EQ(PeriodicImageMobilityModel::SourceOf(q), q, "not an image");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief HighwayWifiHelper builds the propagation the options ask for, whatever the radio.
 */
class PropagationHelperTestCase : public TestCase
{
  public:
    PropagationHelperTestCase()
        : TestCase("HighwayWifiHelper: two-ray by default, WINNER+ B1 on request, shadowing "
                   "before Nakagami, FadingMargin widened for shadowing")
    {
    }

  private:
    /// \return the helper's loss and channel after installing one node
    std::pair<Ptr<PeriodicPropagationLossModel>, Ptr<Channel>> Build(HighwayWifiHelper& wifi)
    {
        NodeContainer nodes;
        nodes.Create(1);
        nodes.Get(0)->AggregateObject(At(Vector(0.0, 0.0, 0.0)));
        wifi.Install(nodes);
        return {wifi.GetPropagationLoss(), wifi.GetChannel()};
    }

    /// \return the FadingMargin of a highway channel
    double Margin(Ptr<Channel> channel)
    {
        DoubleValue v;
        channel->GetAttribute("FadingMargin", v);
        return v.Get();
    }

    void DoRun() override
    {
        NS_TEST_EXPECT_MSG_EQ(HighwayWifiHelper::IsPropagation("two-ray"), true, "two-ray");
        NS_TEST_EXPECT_MSG_EQ(HighwayWifiHelper::IsPropagation("winner-b1"), true, "winner-b1");
        NS_TEST_EXPECT_MSG_EQ(HighwayWifiHelper::IsPropagation("winner"), false, "winner");
        NS_TEST_EXPECT_MSG_EQ(HighwayWifiHelper::IsPropagation(""), false, "empty");

        {
            HighwayWifiHelper wifi;
            NS_TEST_EXPECT_MSG_EQ(wifi.GetPropagation(), "two-ray", "default");
            NS_TEST_EXPECT_MSG_EQ(wifi.GetFadingMargin(), 0.0, "no fading, no margin");
            auto [loss, channel] = Build(wifi);
            NS_TEST_EXPECT_MSG_NE(
                DynamicCast<TwoRayGroundPropagationLossModel>(loss->GetDeterministic()),
                nullptr,
                "two-ray by default");
            NS_TEST_EXPECT_MSG_EQ(loss->GetFading(), nullptr, "no fading by default");
            NS_TEST_EXPECT_MSG_EQ(Margin(channel), 13.0, "channel default");
            Simulator::Destroy();
        }
        for (const std::string kind : {"highway", "stock"})
        {
            HighwayWifiHelper wifi;
            wifi.SetChannelKind(kind);
            wifi.SetPropagation("winner-b1");
            wifi.SetShadowing(3.0);
            wifi.SetShadowingDecorrelation(25.0);
            auto [loss, channel] = Build(wifi);
            NS_TEST_EXPECT_MSG_NE(
                DynamicCast<WinnerB1PropagationLossModel>(loss->GetDeterministic()),
                nullptr,
                kind << ": WINNER+ B1");
            NS_TEST_EXPECT_MSG_EQ_TOL(loss->GetDeterministicRxPower(23.0, 240.0),
                                      23.0 - 104.8498,
                                      1e-4,
                                      kind << ": WINNER+ B1 at 240 m with 1.5 m antennas");
            Ptr<LogNormalShadowingLossModel> shadowing =
                DynamicCast<LogNormalShadowingLossModel>(loss->GetFading());
            NS_TEST_ASSERT_MSG_NE(shadowing, nullptr, kind << ": shadowing as the fading part");
            DoubleValue sigma;
            DoubleValue distance;
            shadowing->GetAttribute("StandardDeviation", sigma);
            shadowing->GetAttribute("DecorrelationDistance", distance);
            NS_TEST_EXPECT_MSG_EQ(sigma.Get(), 3.0, kind << ": sigma");
            NS_TEST_EXPECT_MSG_EQ(distance.Get(), 25.0, kind << ": decorrelation");
            NS_TEST_EXPECT_MSG_EQ(shadowing->GetNext(), nullptr, kind << ": no Nakagami");
            NS_TEST_EXPECT_MSG_EQ_TOL(wifi.GetFadingMargin(), 13.0, 1e-12, kind << ": margin");
            if (kind == "highway")
            {
                NS_TEST_EXPECT_MSG_EQ_TOL(Margin(channel), 13.0, 1e-12, "13/3 sigma");
            }
            Simulator::Destroy();
        }
        {
            HighwayWifiHelper wifi;
            wifi.SetShadowing(6.0);
            wifi.SetNakagami(true);
            auto [loss, channel] = Build(wifi);
            Ptr<PropagationLossModel> fading = loss->GetFading();
            NS_TEST_EXPECT_MSG_NE(DynamicCast<LogNormalShadowingLossModel>(fading),
                                  nullptr,
                                  "shadowing first");
            NS_TEST_EXPECT_MSG_NE(DynamicCast<NakagamiPropagationLossModel>(fading->GetNext()),
                                  nullptr,
                                  "then Nakagami");
            NS_TEST_EXPECT_MSG_EQ_TOL(Margin(channel), 13.0 + 26.0, 1e-12, "Nakagami + 13/3 sigma");
            Simulator::Destroy();
        }
        {
            HighwayWifiHelper wifi;
            wifi.SetNakagami(true);
            auto [loss, channel] = Build(wifi);
            NS_TEST_EXPECT_MSG_NE(DynamicCast<NakagamiPropagationLossModel>(loss->GetFading()),
                                  nullptr,
                                  "Nakagami alone, as before");
            NS_TEST_EXPECT_MSG_EQ(wifi.GetFadingMargin(), 13.0, "Nakagami's margin");
            NS_TEST_EXPECT_MSG_EQ(Margin(channel), 13.0, "Nakagami's margin unchanged");
            Simulator::Destroy();
        }
        {
            HighwayWifiHelper wifi;
            wifi.SetShadowing(3.0);
            wifi.SetChannelAttribute("FadingMargin", DoubleValue(20.0));
            auto [loss, channel] = Build(wifi);
            NS_TEST_EXPECT_MSG_EQ(Margin(channel), 20.0, "an explicit FadingMargin is kept");
            NS_TEST_EXPECT_MSG_EQ(wifi.GetFadingMargin(), 20.0, "and reported");
            Simulator::Destroy();
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Frames over 802.11p at the edge of WINNER+ B1's decoding range: shadowing per frame
 * gives some, shadowing per link all or none.
 */
class ShadowingReceptionTestCase : public TestCase
{
  public:
    ShadowingReceptionTestCase()
        : TestCase("802.11p at 242 m with WINNER+ B1 (-82 dBm): all frames without shadowing at "
                   "200 m, none at 300 m; about half with 3 dB per frame; all or none per link")
    {
    }

  private:
    /**
     * \brief Node 0 broadcasts frames every 50 ms to node 1 at a distance.
     * \return the frames node 1's socket received
     */
    uint32_t Received(const std::string& kind,
                      double distance,
                      double sigma,
                      double decorrelation,
                      uint32_t frames,
                      int64_t stream)
    {
        RngSeedManager::SetSeed(1);
        RngSeedManager::SetRun(1);
        NodeContainer nodes;
        nodes.Create(2);
        nodes.Get(0)->AggregateObject(At(Vector(1000.0, -5.25, 0.0)));
        nodes.Get(1)->AggregateObject(At(Vector(1000.0 + distance, -5.25, 0.0)));
        HighwayWifiHelper wifi;
        wifi.SetChannelKind(kind);
        wifi.SetPropagation("winner-b1");
        wifi.SetShadowing(sigma);
        wifi.SetShadowingDecorrelation(decorrelation);
        NetDeviceContainer devices = wifi.Install(nodes);
        wifi.AssignStreams(devices, stream);
        PacketSocketHelper sockets;
        sockets.Install(nodes);
        std::vector<Ptr<Socket>> keep;
        uint32_t received = 0;
        for (uint32_t i = 0; i < 2; ++i)
        {
            Ptr<WifiNetDevice> dev = DynamicCast<WifiNetDevice>(devices.Get(i));
            Ptr<Socket> socket =
                Socket::CreateSocket(nodes.Get(i), PacketSocketFactory::GetTypeId());
            PacketSocketAddress local;
            local.SetSingleDevice(dev->GetIfIndex());
            local.SetProtocol(0x88b5);
            socket->Bind(local);
            PacketSocketAddress remote = local;
            remote.SetPhysicalAddress(dev->GetBroadcast());
            socket->Connect(remote);
            keep.push_back(socket);
            if (i == 1)
            {
                socket->SetRecvCallback(Callback<void, Ptr<Socket>>([&received](Ptr<Socket> s) {
                    Address from;
                    while (s->RecvFrom(from))
                    {
                        ++received;
                    }
                }));
            }
        }
        for (uint32_t k = 0; k < frames; ++k)
        {
            Ptr<Socket> socket = keep[0];
            Simulator::Schedule(Seconds(0.01 + 0.05 * k),
                                [socket]() { socket->Send(Create<Packet>(200)); });
        }
        Simulator::Stop(Seconds(0.05 * frames + 0.1));
        Simulator::Run();
        Simulator::Destroy();
        return received;
    }

    void DoRun() override
    {
        const uint32_t frames = 200;
        for (const std::string kind : {"highway", "stock"})
        {
            NS_TEST_EXPECT_MSG_EQ(Received(kind, 200.0, 0.0, 0.0, 20, 1),
                                  20u,
                                  kind << ": -78.6 dBm, every frame");
            NS_TEST_EXPECT_MSG_EQ(Received(kind, 300.0, 0.0, 0.0, 20, 1),
                                  0u,
                                  kind << ": -85.5 dBm, below preamble detection");
            // At 242 m the mean power is -82 dBm: about half the frames with 3 dB per frame
            // (binomial standard deviation 7 frames).
            const uint32_t perFrame = Received(kind, 242.0, 3.0, 0.0, frames, 1);
            NS_TEST_EXPECT_MSG_GT(perFrame, 60u, kind << ": per frame, received " << perFrame);
            NS_TEST_EXPECT_MSG_LT(perFrame, 140u, kind << ": per frame, received " << perFrame);
            NS_TEST_EXPECT_MSG_EQ(Received(kind, 242.0, 3.0, 0.0, frames, 1),
                                  perFrame,
                                  kind << ": same streams, same receptions");
            // Per link, with a fixed distance: one value for every frame.
            uint32_t all = 0;
            uint32_t none = 0;
            for (int64_t stream = 1; stream <= 8; ++stream)
            {
                const uint32_t perLink = Received(kind, 242.0, 3.0, 25.0, 40, stream * 100);
                NS_TEST_EXPECT_MSG_EQ((perLink == 0 || perLink == 40),
                                      true,
                                      kind << ": per link, received " << perLink << " of 40");
                all += perLink == 40;
                none += perLink == 0;
            }
            NS_TEST_EXPECT_MSG_GT(all, 0u, kind << ": some links above -82 dBm");
            NS_TEST_EXPECT_MSG_GT(none, 0u, kind << ": some links below");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The highway propagation models.
 */
class PropagationTestSuite : public TestSuite
{
  public:
    PropagationTestSuite()
        : TestSuite("intent-sharing-propagation", UNIT)
    {
        AddTestCase(new WinnerB1TestCase, TestCase::QUICK);
        AddTestCase(new ShadowingIndependentTestCase, TestCase::QUICK);
        AddTestCase(new ShadowingCorrelatedTestCase, TestCase::QUICK);
        AddTestCase(new PropagationHelperTestCase, TestCase::QUICK);
        AddTestCase(new ShadowingReceptionTestCase, TestCase::QUICK);
    }
};

static PropagationTestSuite g_propagationTestSuite; //!< Static variable for registration
