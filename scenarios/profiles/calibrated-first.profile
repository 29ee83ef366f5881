# highway-intent profile calibrated-first: the best trial of scenarios/calibrate.py
# (exported as calibrated on 2026-12-24; renamed on 2026-12-25, when the fit at the study's
# warm-up and measured time took the name; kept so that the manual's first-fit figures can be
# re-run)
# Fitted to the published no-obstacle Tables I-II at reduced scale: 2 km road, 60 s measured after a 30 s warm-up, RngRun 1-3, no obstacle, --channel=wave --radio=abstract --ns3::MscmApplication::PlanAhead=4.
# Objective 6.1568: sum over the four cells of ((% successful - published) / 10)^2 + ln(successful /veh/h ratio)^2 + ln(unsuccessful /veh/h ratio)^2.
# Options given on the command line override these.
# A first fit: 40 trials (TPE, 3 seeds each, median pruning between seeds) over 11 choices, made with
#   scenarios/calibrate.py DIR --budget 40 --seeds 3 --set channel=wave --set radio=abstract \
#       --set ns3::MscmApplication::PlanAhead=4
# on 2026-12-24 (manual, Validation, Calibration). On fresh seeds (RngRun 4-8, same scale) its
# objective is 8.25, against 32.05 for the study's text (trial 0); at the study's scale (5 km,
# 600 s after 120 s, RngRun 1-5) 10.7, against 36.3 for the text.

--ns3::HighwayTraffic::CarPoliteness=0.05  # trial 6, objective 6.1568, study /work/camp/calib1, 2026-12-24 01:07 UTC
--ns3::HighwayTraffic::TruckPoliteness=0.05  # trial 6, objective 6.1568, study /work/camp/calib1, 2026-12-24 01:07 UTC
--ns3::HighwayTraffic::CarChangeThreshold=0.24  # trial 6, objective 6.1568, study /work/camp/calib1, 2026-12-24 01:07 UTC
--ns3::HighwayTraffic::TruckChangeThreshold=0.24  # trial 6, objective 6.1568, study /work/camp/calib1, 2026-12-24 01:07 UTC
--ns3::HighwayTraffic::LaneChangeInterval=0.9s  # trial 6, objective 6.1568, study /work/camp/calib1, 2026-12-24 01:07 UTC
--ns3::CoordinationController::CheckInterval=0.8s  # trial 6, objective 6.1568, study /work/camp/calib1, 2026-12-24 01:07 UTC
--ns3::CoordinationController::Separation=1000  # trial 6, objective 6.1568, study /work/camp/calib1, 2026-12-24 01:07 UTC
--ns3::CoordinationController::LaneChangeDuration=2.2s  # trial 6, objective 6.1568, study /work/camp/calib1, 2026-12-24 01:07 UTC
--directions=overtaking  # trial 6, objective 6.1568, study /work/camp/calib1, 2026-12-24 01:07 UTC
--benefit=full-incentive  # trial 6, objective 6.1568, study /work/camp/calib1, 2026-12-24 01:07 UTC
--dPred=540  # trial 6, objective 6.1568, study /work/camp/calib1, 2026-12-24 01:07 UTC
--intentPolicy=tracking  # trial 6, objective 6.1568, study /work/camp/calib1, 2026-12-24 01:07 UTC
--channel=wave  # every calibration run's setting (--set), not fitted; study /work/camp/calib1
--radio=abstract  # every calibration run's setting (--set), not fitted; study /work/camp/calib1
--ns3::MscmApplication::PlanAhead=4  # every calibration run's setting (--set), not fitted; study /work/camp/calib1
