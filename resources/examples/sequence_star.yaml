# Sequence*, a sequence with memory (from the built-in library)
#
# `mission` is a `t/sequence_star` over three steps: each step is ticked until it finishes and never
# again after, so a flight that has taken off does not take off again when the altitude drops.
#
# Try:
# - Step (F10): `take_off` turns SUCCESS at tick 2 (altitude 10). At tick 3 the altitude is 0, yet
#   `take_off` stays SUCCESS: its latch no longer ticks it (it is drawn dimmed). At tick 4 `fly_to_goal`
#   succeeds (distance 0.5), `land` sets `landed` to 1 and `mission` is SUCCESS, and stays so at tick 5.
# - Double-click `mission` (or press E) to expand it: one latch per child, `_mission_latch_0` to `_2`;
#   expand a latch to see its mask.
# - Compare with a plain sequence: in the YAML text (View > YAML Text) write `type: sequence` for
#   `mission`: from tick 3 `take_off` is ticked again, is RUNNING, and `mission` never succeeds.
# From the command line: treeplate-cli run sequence_star.yaml --states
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
