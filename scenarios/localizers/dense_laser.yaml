# A localizer for dense short-range scanners (Hokuyo URG class, 500+ beams,
# 5.6 m) on a robot with good odometry, in halls with people, for
# `dsmcl replay --localizer` or one entry of a scenario's localizers list.
# Measured on the UoB lgfloor2.bag with its map (sim/logs/README.md "Fit to
# the map"): global localization converges 5.0-7.2 s into the log, then
# 81.7-81.9% of beams end within 10 cm of a map obstacle in every one of
# seeds 1-80 (the ceiling, the best pose near each estimate, is about 82%),
# against 60-69% with the defaults.
# Not for sparse scans: on the Intel log it tracks with a p95 of about 23 cm.
name: dense_laser
likelihood_field:
  max_beams: 0        # every valid beam: about 290 per scan on lgfloor2.bag
  hit_stddev: 0.08    # sharper than the default 0.15, which the dense scan supports
  # z_rand 0.5 beside z_hit 0.95: people and chairs the map lacks (about 18%
  # of the beams). Seeds 1-10: 81.7-81.9% at 0.35-0.7, 79.3-81.3% at 0.2.
  random_weight: 0.5
motion:
  # Odometry this good is trusted more than the default alpha3 0.1: with it,
  # people walking ahead along a corridor pulled the estimate back by up to
  # 2.5 m (seeds 18, 19 near 125-145 s). Seeds 1-40 at 80% or more: 36 at
  # 0.1, 39 at 0.07, all 40 at 0.05 and at 0.03.
  translation_noise_from_translation: 0.03
recovery:
  # Augmented MCL reads a crowd passing the laser as a kidnapping and
  # scatters uniform samples; off, the filter keeps its one hypothesis.
  alpha_slow: 0
