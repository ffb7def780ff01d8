# The paper's Latch (SPEC §8): `example` remembers the first S or F of its child `c`.
templates:
  latch:                       # remembers the first S or F of its child
    args: {required: [child]}
    nodes:
      $name: {type: skipper, children: [~mask, $child]}
      ~mask: {type: condition, S: __STATE__$child = SUCCESS, F: __STATE__$child = FAILURE, R: default}
    children: [$child]
nodes:
  example: {type: t/latch, child: c}
  c: {type: condition, S: x = 1, F: x = 2, R: default}
samples: [{x: 0}, {x: 0}, {x: 1}, {x: 2}, {x: 0}]
