# ABTM-1 style: common, variables, set; the tree through children lists.
common:
  root_child: main   # the root
  parameters:
    online: 1

variables:
  input: ["error_code", "start_tree", 'SIG_go']
  output_no_send_zero: ["cmd_start", "cmd_land" ]

set:
  START_ERROR: 5

templates:
  latch:
    args:
      required: [child]
      optional:
        mem: ~mem

    nodes:
      $name:
        type: skipper
        children: [~cond, ~sel]

      # remembered: the latch keeps its first S or F
      ~cond:
        type: condition
        S: ~sub = 1 & $mem = 1
        F: ~sub = 2 & $mem = 1
        R: default

      ~sel:
        type: selector
        children: [~seq, ~remember_F]

      ~seq:
        type: sequence
        children: [$child, ~remember_S]

      ~remember_F:
        type: action
        assign:
          $mem: 1
          ~sub: 2

      ~remember_S:
        type: action
        assign:
          $mem: 1
          ~sub: 1

    children: [$child]

nodes:
  main:
    type: parallel
    children: [error_handler, main_sequence]

  error_handler:
    type: sequence
    children: [start_error_if, start_error_action]

  start_error_if:
    type: condition
    S: error_code = START_ERROR
    R: default

  start_error_action:
    type: action
    assign:
      cmd_land: 1

  main_sequence:
    type: sequence
    children: [on_start, go_once]

  on_start:
    type: condition
    S: start_tree = 777
    F: start_tree < 0
    R: default

  go_once:
    type: t/latch
    child: go

  go:
    type: action
    assign:
      cmd_start: 1
