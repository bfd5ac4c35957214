# A localizer for dense short-range scanners (Hokuyo URG class, 500+ beams,
# 5.6 m) on a robot with good odometry, in halls with people, for
# `dsmcl replay --localizer` or one entry of a scenario's localizers list.
# Measured on the UoB lgfloor2.bag with its map (sim/logs/README.md "Fit to
# the map"): global localization converges 5.0-7.2 s into the log, then
# 81.7-81.9% of beams end within 10 cm of a map obstacle in each of seeds
# 1-80 (the best pose near each estimate reaches about 82%), against 60-69%
# with the defaults of the time (80.9-81.7% with today's, seeds 1-10, which
# weigh by a field this sharp once tracking).
# Limitation: tuned and evaluated on that one bag (no ground truth there, and
# the fit measure rewards what a sharp likelihood field optimizes); "good
# odometry" is what the tuning found, not a measurement of the robot.
# Not for sparse scans: on the Intel log it tracks with a p95 of about 23 cm.
name: dense_laser
likelihood_field:
  max_beams: 0        # every valid beam: about 290 per scan on lgfloor2.bag
  hit_stddev: 0.08    # sharper than the default 0.15, which the dense scan supports
  # z_rand 0.5 beside z_hit 0.95: people and chairs the map lacks (about 18%
  # of the beams). With alpha3 0.03, seeds 1-40: 81.7-81.9% at 0.5,
  # 80.8-81.6% at 0.2 (a margin, not what makes every seed pass).
  random_weight: 0.5
  # As tuned, before the defaults had a tracking field (the same 0.08 / 0.5
  # here) and the occluded-beams rule: the figures above are this file's.
  tracking_hit_stddev: 0
motion:
  # Odometry this good is trusted more than the default alpha3 0.1: with it,
  # people walking ahead along the corridor at 125-145 s pulled the estimate
  # back by up to 2.6 m against a seed that tracked (seeds 18, 19). With z_rand
  # 0.5, seeds 1-40 at 80% or more: 36 at 0.1, 39 at 0.07, all 40 at 0.05 and
  # at 0.03. This is the setting that makes every seed pass.
  translation_noise_from_translation: 0.03
recovery:
  # Augmented MCL reads a crowd passing the laser as a kidnapping and
  # scatters uniform samples; off, the filter keeps its one hypothesis.
  alpha_slow: 0
  occlusion_margin: 0
