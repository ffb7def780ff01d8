# Comments in every place a hand-written file has them.
# The header is two lines long.

# A comment before the templates section.
templates:
  # the gate remembers its child's first S
  gate:   # end of the template's key
    args: {required: [child]}   # one argument
    # before the template's nodes
    nodes:
      $name: {type: skipper, children: [~mask, $child]}   # the root of the template
      # the mask, commented above
      ~mask:
        type: condition      # block style here
        S: "__STATE__$child = SUCCESS"   # double-quoted
        R: default
    children: [$child]   # its view children

# Before the nodes.
nodes:
  # the root, commented above
  root:   # the root's key
    type: sequence   # the type
    children: [check, 'g', work]   # three children
  # the check
  check: {type: condition, S: x > 1, R: default}   # and at the end

  # between entries, after a blank line
  g: {type: t/gate, child: after}
  after:
    type: condition
    S: '__STATE__check = SUCCESS'   # single-quoted
    # inside a node, between its fields
    R: default
  work:
    type: selector
    children:   # a block list
      - step_a   # first item
      # between items
      - step_b   # second item
  step_a: {type: action, assign: {x: 1}}
  step_b:
    type: action
    assign:
      x: 2   # the last value
      y: "3"
# Before the samples.
samples: [{x: 0}, {x: 2}]   # flow samples
# The end of the file.
