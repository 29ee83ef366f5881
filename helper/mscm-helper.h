/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_MSCM_HELPER_H
#define INTENT_SHARING_MSCM_HELPER_H

#include "ns3/application-container.h"
#include "ns3/coordination-controller.h"
#include "ns3/highway-wifi-helper.h"
#include "ns3/ideal-mscm-channel.h"
#include "ns3/mscm-decoder.h"
#include "ns3/mscm-fleet.h"
#include "ns3/mscm-transport.h"
#include "ns3/net-device-container.h"
#include "ns3/node-container.h"
#include "ns3/object-factory.h"

#include <string>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Puts the MSCM service on the vehicles of a highway in one call: the channel (ideal,
 * or IEEE 802.11p through ns-3's wave module), one MscmTransport per vehicle on it
 * (IdealMscmTransport or NetDeviceMscmTransport: the only place that chooses), one
 * MscmApplication per vehicle holding its transport, and the MscmFleet that registers them
 * and runs them after every traffic step on the run's CoordinationController.
 *
 * \code
 *   Ptr<CoordinationController> c = CreateObject<CoordinationController>();
 *   c->Install(traffic);
 *   MscmHelper mscm;
 *   mscm.SetChannel("wave");
 *   ApplicationContainer apps = mscm.Install(c, vehicles);
 *   mscm.AssignStreams(apps, 100);
 * \endcode
 *
 * 802.11p (HighwayWifiHelper): Wifi80211pHelper + NqosWaveMacHelper (OCB, 10 MHz), 6 Mb/s,
 * broadcast through packet sockets (no IP stack), YANS PHYs at 23 dBm, two-ray ground loss at
 * 5.9 GHz on the periodic road's minimum-image distance, optionally Nakagami fading, on the
 * module's scalable channel (or stock YansWifiChannel).
 */
class MscmHelper
{
  public:
    MscmHelper();

    /**
     * \param channel "ideal" or "wave"
     * \return false if the name is unknown
     */
    bool SetChannel(const std::string& channel);

    /// \return "ideal" or "wave"
    std::string GetChannel() const
    {
        return m_wave ? "wave" : "ideal";
    }

    /**
     * \param name attribute of ns3::MscmApplication
     * \param value its value
     */
    void SetApplicationAttribute(const std::string& name, const AttributeValue& value);

    /**
     * \param name attribute of ns3::IdealMscmChannel
     * \param value its value
     */
    void SetIdealChannelAttribute(const std::string& name, const AttributeValue& value);

    /**
     * \param name attribute of ns3::VehiclePerception (every vehicle's)
     * \param value its value
     */
    void SetPerceptionAttribute(const std::string& name, const AttributeValue& value);

    /**
     * \param name attribute of ns3::NetDeviceMscmTransport (802.11p)
     * \param value its value
     */
    void SetDeviceTransportAttribute(const std::string& name, const AttributeValue& value);

    /**
     * \brief The 802.11p set-up (channel kind "highway" or "stock", transmit power,
     * sensitivity, interference floor, fading) for programs to adjust before Install.
     * \return the radio helper
     */
    HighwayWifiHelper& GetRadio()
    {
        return m_radio;
    }

    /**
     * \brief Writes pcap files (radiotap 802.11 frames) of some vehicles' devices.
     * \param prefix file name prefix
     * \param vehicles the vehicles (empty: all)
     */
    void EnablePcap(const std::string& prefix, const std::vector<uint32_t>& vehicles = {});

    /**
     * \brief Mixed fleets: the share of the vehicles that carry the MSCM service (one
     * application and one radio each); the others send and receive nothing and are neither
     * HV nor RV. Install draws, in identifier order, one uniform number u per vehicle that is
     * not an obstacle from its own stream (SetEquipmentStream), and equips the vehicle if
     * u < the share of its class. The same seed therefore nests the equipped fleets of
     * different shares (the 25 % fleet is part of the 50 % one). With both shares 1 (the
     * default) nothing is drawn and every vehicle is equipped, as without this call.
     * \param carShare share of the cars, in [0, 1]
     * \param truckShare share of the trucks, in [0, 1]
     */
    void SetPenetration(double carShare, double truckShare);

    /// \param share share of every vehicle class, in [0, 1] (SetPenetration(share, share))
    void SetPenetration(double share)
    {
        SetPenetration(share, share);
    }

    /// \param stream the random stream of the equipment draw (default 999)
    void SetEquipmentStream(int64_t stream)
    {
        m_equipmentStream = stream;
    }

    /**
     * \return by vehicle identifier, 1 if the last Install equipped it (empty if every
     * vehicle is: both shares 1); obstacles are 0 once anything is drawn
     */
    const std::vector<uint8_t>& GetEquipped() const;

    /**
     * \param id vehicle identifier
     * \return true if the last Install equipped it (an obstacle only when nothing was drawn)
     */
    bool IsEquipped(uint32_t id) const
    {
        const std::vector<uint8_t>& equipped = GetEquipped();
        return equipped.empty() || (id < equipped.size() && equipped[id]);
    }

    /**
     * \brief What every vehicle's objects are configured with, for the record of a run: an
     * application, a transport (for the channel of SetChannel) and a perception created
     * exactly as Install creates them, but installed nowhere (so that a run whose fleet has
     * no equipped vehicle records the same attributes as any other).
     * \return the application, the transport and the perception
     */
    std::vector<Ptr<Object>> CreateTemplates() const;

    /**
     * \brief Checks the applications' attributes against the traffic's time step (their
     * timers run after traffic steps, so a period shorter than the step cannot be kept).
     * \param step the traffic's time step
     * \return an empty string if they are consistent, else the attribute, its value and the
     * allowed range
     */
    std::string CheckConfiguration(Time step) const;

    /**
     * \brief Installs the channel, the fleet (GetFleet) and one application per equipped
     * vehicle (node i is vehicle i; SetPenetration), and tells the fleet which vehicles are
     * equipped.
     * Obstacles do not communicate (their nodes keep a radio device on 802.11p, which never
     * transmits); unequipped vehicles have no radio device at all.
     * \param controller the run's controller, already installed on the traffic
     * \param vehicles the vehicles' nodes
     * \return the applications, in vehicle order (obstacles and unequipped vehicles left
     * out)
     */
    ApplicationContainer Install(Ptr<CoordinationController> controller, NodeContainer vehicles);

    /**
     * \param id vehicle identifier
     * \return its 802.11p device of the last Install (null: ideal channel, or unequipped)
     */
    Ptr<NetDevice> GetDevice(uint32_t id) const
    {
        return id < m_deviceOf.size() ? m_deviceOf[id] : nullptr;
    }

    /// \return the 802.11p devices of the last Install, in vehicle order (empty on the ideal
    /// channel)
    const NetDeviceContainer& GetDevices() const
    {
        return m_devices;
    }

    /// \return the equipped vehicles of the last Install (null before Install)
    Ptr<MscmFleet> GetFleet() const
    {
        return m_fleet;
    }

    /// \return the ideal channel of the last Install (null on 802.11p)
    Ptr<IdealMscmChannel> GetIdealChannel() const
    {
        return m_ideal;
    }

    /**
     * \brief Fixed random streams for the applications (and the radio's fading).
     * \param apps the applications of Install
     * \param stream the first stream
     * \return the number of streams used
     */
    int64_t AssignStreams(ApplicationContainer apps, int64_t stream);

  private:
    /// \brief Installs the 802.11p devices.
    void InstallRadio(Ptr<CoordinationController> controller, NodeContainer vehicles);

    /**
     * \brief Draws which vehicles are equipped (SetPenetration).
     * \param st the traffic's state
     * \return by identifier, 1 if equipped (empty: all)
     */
    std::vector<uint8_t> DrawEquipped(const TrafficState& st) const;

    /**
     * \param id vehicle identifier
     * \return a transport for it on the channel of this Install, set up
     */
    Ptr<MscmTransport> CreateTransport(uint32_t id);

    ObjectFactory m_appFactory;             //!< MscmApplication factory
    ObjectFactory m_idealFactory;           //!< IdealMscmChannel factory
    ObjectFactory m_deviceTransportFactory; //!< NetDeviceMscmTransport factory
    ObjectFactory m_perceptionFactory;      //!< VehiclePerception factory
    Ptr<MscmDecoder> m_decoder;             //!< the run's decoder
    bool m_wave = false;                    //!< 802.11p or ideal
    HighwayWifiHelper m_radio;              //!< the 802.11p set-up
    std::string m_pcapPrefix;               //!< pcap prefix, empty: none
    std::vector<uint32_t> m_pcapVehicles;   //!< pcap vehicles, empty: all
    NetDeviceContainer m_devices;           //!< 802.11p devices
    std::vector<Ptr<NetDevice>> m_deviceOf; //!< by vehicle identifier (null: none)
    double m_carShare = 1.0;                //!< equipped share of the cars
    double m_truckShare = 1.0;              //!< equipped share of the trucks
    int64_t m_equipmentStream = 999;        //!< stream of the equipment draw
    Ptr<MscmFleet> m_fleet;                 //!< the equipped vehicles
    Ptr<IdealMscmChannel> m_ideal;          //!< ideal channel
};

} // namespace ns3

#endif /* INTENT_SHARING_MSCM_HELPER_H */
