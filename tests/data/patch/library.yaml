# A template library: templates and vars only, no nodes.
vars:
  hits: 0   # how often a probe was S

templates:
  # Counts the ticks its child is S.
  counted:
    args:
      required: [child]
      optional: {by: 1}
    nodes:
      $name:
        type: sequence
        children:
        - $child
        - ~count
      ~count:
        type: action
        assign: {hits: hits + $by}   # the count
    children: [$child]

  # Fails once its child did.
  sticky:
    args: {required: [child]}
    nodes:
      $name: {type: selector, children: [~seen, $child]}
      ~seen: {type: condition, F: __STATE__$child = FAILURE, R: default}
    children: [$child]
