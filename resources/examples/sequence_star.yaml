# Sequence* from the built-in library: three steps, each ticked until it finishes and never again after.
vars:
  battery: 100
nodes:
  mission:
    type: t/sequence_star
    children: [take_off, fly_to_goal, land]
  take_off:
    type: condition
    S: altitude > 9
    R: default
  fly_to_goal:
    type: condition
    S: distance < 1
    F: battery < 20
    R: default
  land:
    type: action
    assign:
      landed: 1
samples:
  - {altitude: 5, distance: 50}
  - {altitude: 10, distance: 50}
  - {altitude: 0, distance: 20}
  - {distance: 0.5}
  - {distance: 30}
