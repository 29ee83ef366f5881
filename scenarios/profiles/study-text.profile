# highway-intent profile study-text: the defaults of every parameter scenarios/calibrate.py
# searches, written out (the study's text as the manual reads it). A run with it is the same
# configuration as one without (same config_id); a calibrated profile differs from it.
--ns3::HighwayTraffic::CarPoliteness=0.2  # default: MOBIL politeness within the typical 0-0.5
--ns3::HighwayTraffic::TruckPoliteness=0.2  # default: as the cars'
--ns3::HighwayTraffic::CarChangeThreshold=0.1  # default: MOBIL, lower end of the typical 0.1-0.2
--ns3::HighwayTraffic::TruckChangeThreshold=0.1  # default: as the cars'
--ns3::HighwayTraffic::LaneChangeInterval=1s  # default: a MOBIL decision every second
--ns3::CoordinationController::CheckInterval=0.1s  # default: a trigger check every traffic step
--ns3::CoordinationController::Separation=500  # default: the study's 500 m
--ns3::CoordinationController::LaneChangeDuration=0s  # default: the model's instant lane change
--directions=overtaking  # default: leftward changes only
--benefit=own-gain  # default: the study's "beneficial for itself"
--dPred=500  # default: the study's d_pred
--intentPolicy=tracking  # default: the tracking rule
