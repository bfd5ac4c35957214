# A localizer for dense short-range scanners (Hokuyo URG class, 500+ beams,
# 5.6 m) in halls with people, for `dsmcl replay --localizer` or one entry of
# a scenario's localizers list. Measured on the UoB lgfloor2.bag with its map
# (sim/logs/README.md "Fit to the map"): global localization converges 5.0-5.7 s
# into the log, then 78.7-81.3% of beams end within 10 cm of a map obstacle
# (seeds 1-10; 80% or more in 8), against 60-69% with the defaults.
# Not for sparse scans: on the Intel log it tracks with a p95 of 23 cm.
name: dense_laser
likelihood_field:
  max_beams: 0        # every valid beam: about 290 per scan on lgfloor2.bag
  hit_stddev: 0.08    # sharper than the default 0.15, which the dense scan supports
  random_weight: 0.2  # z_rand 0.2 beside z_hit 0.95: people and chairs the map lacks (about 18% of the beams)
recovery:
  # Augmented MCL reads a crowd passing the laser as a kidnapping and
  # scatters uniform samples; off, the filter keeps its one hypothesis.
  alpha_slow: 0
