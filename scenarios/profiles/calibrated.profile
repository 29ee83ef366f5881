# highway-intent profile calibrated: the best trial of scenarios/calibrate.py
# Fitted to the published no-obstacle Tables I-II at reduced scale: 2 km road, 600 s measured after a 120 s warm-up, RngRun 1-3, no obstacle, --channel=wave --radio=abstract.
# Objective 5.1154: sum over the four cells of ((% successful - published) / 10)^2 + ln(successful /veh/h ratio)^2 + ln(unsuccessful /veh/h ratio)^2.
# Options given on the command line override these.
# The fit at the study's warm-up and measured time on a 2 km road (manual, Validation,
# "Calibration on Tables I and II"): 40 trials (TPE, 3 seeds each, median pruning between
# seeds) over 11 choices, started from the first fit's profile (then calibrated, now
# calibrated-first), made with
#   scenarios/calibrate.py calT --length 2000 --warmup 120 --duration 600 --seeds 3 --budget 40 \
#       --start-from calibrated --jobs 2
# on 2026-12-25; its record: scenarios/calibrations/calT.json.

--ns3::HighwayTraffic::CarPoliteness=0.05  # trial 22, objective 5.1154, study /work/camp/calT, 2026-12-25 08:09 UTC
--ns3::HighwayTraffic::TruckPoliteness=0.05  # trial 22, objective 5.1154, study /work/camp/calT, 2026-12-25 08:09 UTC
--ns3::HighwayTraffic::CarChangeThreshold=0.04  # trial 22, objective 5.1154, study /work/camp/calT, 2026-12-25 08:09 UTC
--ns3::HighwayTraffic::TruckChangeThreshold=0.04  # trial 22, objective 5.1154, study /work/camp/calT, 2026-12-25 08:09 UTC
--ns3::HighwayTraffic::LaneChangeInterval=1.5s  # trial 22, objective 5.1154, study /work/camp/calT, 2026-12-25 08:09 UTC
--ns3::CoordinationController::CheckInterval=0.9s  # trial 22, objective 5.1154, study /work/camp/calT, 2026-12-25 08:09 UTC
--ns3::CoordinationController::Separation=520  # trial 22, objective 5.1154, study /work/camp/calT, 2026-12-25 08:09 UTC
--ns3::CoordinationController::LaneChangeDuration=2.1s  # trial 22, objective 5.1154, study /work/camp/calT, 2026-12-25 08:09 UTC
--directions=overtaking  # trial 22, objective 5.1154, study /work/camp/calT, 2026-12-25 08:09 UTC
--benefit=full-incentive  # trial 22, objective 5.1154, study /work/camp/calT, 2026-12-25 08:09 UTC
--dPred=540  # trial 22, objective 5.1154, study /work/camp/calT, 2026-12-25 08:09 UTC
--intentPolicy=tracking  # trial 22, objective 5.1154, study /work/camp/calT, 2026-12-25 08:09 UTC
--channel=wave  # every calibration run's setting (--set), not fitted; study /work/camp/calT
--radio=abstract  # every calibration run's setting (--set), not fitted; study /work/camp/calT
