# A patrol built from an imported template library
#
# `import: [skills_library.yaml]` brings in the templates `when`, `visit` and `wait` from the file beside
# this one; the tree below is written with them only. `round` is a Sequence* from the built-in library.
#
# Try:
# - Step (F10): `patrol` is RUNNING at ticks 1 to 3 and SUCCESS at tick 4. `to_a` is SUCCESS at tick 1,
#   `to_b` stays at place 2 for 3 ticks (SUCCESS at tick 3), `to_c` sets position 3 at tick 3 and
#   succeeds at tick 4.
# - Double-click `to_b` to expand it: its `~stay` member is itself a templated node (`_to_b_stay`, a
#   `wait`); expand that one too to see its counter `__to_b_stay_waited` at work in the Memory panel.
# - The Library dock lists the imported templates; right-click one > Open template shows it on its tab.
# - Reset (Ctrl+R), set `battery` to 10 in the Memory panel and Step: `patrol` is FAILURE (the `when`
#   condition `_patrol_if` is false) and `round` is not ticked.
# From the command line: treeplate-cli run patrol.yaml --ticks 4 --states
import: [skills_library.yaml]

vars:
  battery: 100

nodes:
  patrol:
    type: t/when
    cond: battery > 20
    child: round
  round:
    type: t/sequence_star
    children: [to_a, to_b, to_c]
  to_a: {type: t/visit, place: 1}
  to_b: {type: t/visit, place: 2, stay: 3}
  to_c: {type: t/visit, place: 3, stay: 2}
