# How a run is carried out and recorded.
duration_s: 10.0
seed: 1                       # seeds the sensor noise (the only randomness)
sensor:
  noise_std_N: 0.0            # Gaussian noise added to each end sensor's reading
output:
  rate_hz: 100.0              # rows per simulated second (every n-th step sampled, not averaged)
  timeseries: true            # write timeseries.csv (false: the summary only)
  tether_links: false         # also write tether_links.csv (link joint positions, at rate_hz)
  compress: false             # gzip the CSVs: timeseries.csv.gz, tether_links.csv.gz
limits:                       # a run stops with exit status 3 past any of these
  max_speed_m_s: 50.0
  max_stretch: 0.25           # tether path length over nominal, minus 1
  max_distance_m: 100.0       # any body from the origin
