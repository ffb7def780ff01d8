# ABTM-2 style: vars, parent fields, templates with args, view and vars.
vars:
  a: 0
  b: 0
  done: 0   # set once

templates:
  condition:
    args:
      required: [parent]
      optional:
        S: default
        F: default

    vars:
      SUCCESS: 1
      FAILURE: 2

    nodes:
      $name:
        parent: $parent
        type: skipper
        children: [~SR, ~FR]
        view: {S: $S, F: $F}

      ~SR:
        parent: $name
        type: condition
        expr: $S
        true_state: SUCCESS   # the state when true

      ~FR:
        parent: $name
        type: condition
        expr: $F
        true_state: FAILURE
    children: []

nodes:
  root:
    parent: ""
    type: sequence
    children: [check, sum, report]

  check:
    parent: root
    type: t/condition
    S: a >= 0
    F: a < 0

  sum:
    parent: root   # the parent again
    type: action
    expr: b = a + 1

  report:
    parent: root
    type: condition
    expr: "b > 0 && __STATE__sum == 1"
    true_state: S
    false_state: F
