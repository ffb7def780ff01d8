# A template library: templates only, no tree (patrol.yaml imports it)
#
# A file like this one holds the templates a team shares: a tree file lists it under `import:` and uses
# its templates as if they were its own (the paper's point: write a behavior once, reuse it anywhere).
# It has no `nodes`, so there is no tree to draw or run here.
#
# Try:
# - Open patrol.yaml (File > Open Example): the Library dock lists `wait`, `visit` and `when` there,
#   with their arguments and the comment above each as its description.
# - Check the templates on their own: treeplate-cli validate skills_library.yaml
templates:
  # RUNNING for $ticks ticks (counted in its own variable `~waited`), then SUCCESS.
  wait:
    args:
      required: [ticks]
    nodes:
      $name:
        type: sequence
        children: [~count, ~enough]
      ~count:
        type: action
        assign:
          ~waited: ~waited + 1
      ~enough:
        type: condition
        S: ~waited >= $ticks
        R: default
    children: []

  # Goes to $place (sets `position`) and stays there $stay ticks: a template that uses another one.
  visit:
    args:
      required: [place]
      optional:
        stay: 1
    nodes:
      $name:
        type: sequence
        children: [~go, ~stay]
      ~go:
        type: action
        assign:
          position: $place
      ~stay:
        type: t/wait
        ticks: $stay
    children: []

  # Ticks $child only while $cond holds; FAILURE otherwise.
  when:
    args:
      required: [cond, child]
    nodes:
      $name:
        type: sequence
        children: [~if, $child]
      ~if:
        type: condition
        S: $cond
        F: default
    children: [$child]
