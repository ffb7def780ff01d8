# CRLF line ends, as written on Windows.
templates:
  twice:   # ticks its child twice
    args: {required: [child]}
    nodes:
      $name: {type: sequence, children: [$child, ~again]}
      ~again: {type: condition, S: __STATE__$child = SUCCESS, R: default}
    children: [$child]

nodes:
  top:
    type: sequence   # the root
    children: [probe, twice_it]
  probe: {type: condition, S: v = 1, F: v = 2, R: default}
  twice_it: {type: t/twice, child: act}
  act:
    type: sequence
    children:
    - set_v
    - check_v   # over two lines
  set_v:
    type: action
    assign: {v: 1}
  check_v:
    type: condition
    S: __STATE__probe = SUCCESS |
      __STATE__set_v = SUCCESS
    R: default
samples:
  - {v: 0}
  - {v: 1}
