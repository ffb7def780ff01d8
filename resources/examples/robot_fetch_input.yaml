# Input samples for robot_fetch.yaml, one per tick
# (File > Open Input Samples in the app; `run --samples` on the command line)
samples:
  - start: 0
  - start: 1
  - at_shelf: 0
  - at_shelf: 1
  - {at_shelf: 0, holding: 1}
  - at_home: 0
  - at_home: 1
