# Deliberate errors, to see the Errors panel
#
# This file opens as far as it can: the tree is drawn, and the Errors panel lists every error and warning
# with its line and column, and says why the tree cannot run until the errors are fixed.
#
# Try:
# - Activate a row of the Errors panel (double-click it): the YAML text shows its line and column.
# - Fix them one by one in the YAML text (View > YAML Text) and watch the list shrink as you type:
#   1. line 25: `ghost` is no node: add one (`ghost: {type: action, assign: {x: 1}}`) or remove it.
#   2. line 28: `x = = 1` is no expression: write `x = 1`.
#   3. line 30: a latch needs its `child` argument: write `{type: t/latch, child: push}` and add a
#      node `push: {type: action, assign: {door: 1}}`.
#   4. line 31: there is no template `blink`: delete the node (and `blinker` in `main`'s children).
#   5. line 34 (a warning, the tree runs with it): `speed` is read but declared nowhere: add
#      `speed: 0` under `vars` or give it in a sample.
# - From the command line: treeplate-cli validate errors.yaml
vars:
  x: 0
nodes:
  main:
    type: sequence
    children: [check, open_door, blinker, close_door]
  check:
    type: selector
    children: [is_open, ghost]
  is_open:
    type: condition
    S: x = = 1
    R: default
  open_door: {type: t/latch}
  blinker: {type: t/blink, times: 3}
  close_door:
    type: condition
    S: speed < 1
    R: default
