# Built-in templates: the Node* family ("control nodes with memory"), for any number of children.
templates:
  # Sequence*: a sequence that does not tick again a child that has finished. Each child is wrapped in a
  # latch; the latches are sequenced. Children: `children: [a, b, c]`, exactly as for a sequence.
  sequence_star:
    args:
      required: [children]
      construct:
        latches: {from: children, V: "~latch_$K"}
    nodes:
      $name:
        type: sequence
        children: $latches
    unpack:
      children:
        nodes:
          ~latch_$K:
            type: t/latch
            child: $V
    children: $children

  # Selector*: a selector that does not tick again a child that has finished: the first child to succeed
  # makes it succeed for good, and a child that failed is skipped on later ticks.
  selector_star:
    args:
      required: [children]
      construct:
        latches: {from: children, V: "~latch_$K"}
    nodes:
      $name:
        type: selector
        children: $latches
    unpack:
      children:
        nodes:
          ~latch_$K:
            type: t/latch
            child: $V
    children: $children
