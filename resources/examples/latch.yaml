# Latch, the paper's first node template
#
# The paper's Fig. 1 (SPEC §8): `example` remembers the first S or F of its child `c`. A latch is a
# skipper over a mask and the child; the mask reads the memory `__STATE__c`, which keeps c's last state
# while c is not ticked. The same `latch` is in the built-in library; this file declares its own.
#
# Try:
# - Step (F10) five times: `example` is RUNNING at ticks 1 and 2 and SUCCESS from tick 3 (x = 1).
#   At tick 4 x is 2, which would make `c` fail, but `c` is not ticked: it keeps SUCCESS (drawn dimmed)
#   and so does `example`. Step Back (Shift+F10) and the timeline show any tick again.
# - Double-click `example` (or press E) to expand it: the mask `_example_mask` and `c` (in yellow, the
#   instance's own child) in a tinted frame.
# - In the Samples panel make the third sample {x: 2}: now `example` latches FAILURE at tick 3.
# From the command line: treeplate-cli run latch.yaml --states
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
