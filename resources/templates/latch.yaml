# Built-in templates: Latch and its resettable variant. A document can use them without declaring them;
# a template of the same name in the document (or an import) takes precedence.
templates:
  # Latch: ticks its child until the child returns S or F, then remembers that result and returns it on
  # every later tick without ticking the child again. It relies on memory: `__STATE__<child>` keeps the
  # child's last state, and a node that is not ticked keeps it (the paper's Fig. 1).
  latch:
    args:
      required: [child]
    nodes:
      $name:
        type: skipper
        children: [~mask, $child]
      ~mask:
        type: condition
        S: __STATE__$child = SUCCESS
        F: __STATE__$child = FAILURE
        R: default
    children: [$child]

  # Resettable latch: a latch whose memory is cleared while the variable `reset` is non-zero. In such a tick
  # it writes UNDEFINED into `__STATE__<child>` and ticks the child again, so the child runs anew.
  latch_reset:
    args:
      required: [child, reset]
    nodes:
      $name:
        type: skipper
        children: [~on_reset, ~mask, $child]
      ~on_reset:
        type: sequence
        children: [~if_reset, ~forget, ~go_on]
      ~if_reset:
        type: condition
        S: $reset ! 0
        R: default
      ~forget:
        type: action
        assign:
          __STATE__$child: UNDEFINED
      ~go_on:
        type: condition
        R: default
      ~mask:
        type: condition
        S: __STATE__$child = SUCCESS
        F: __STATE__$child = FAILURE
        R: default
    children: [$child]
