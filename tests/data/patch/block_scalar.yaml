# Literal and folded block scalars, and a plain scalar over lines.
memory: javascript
vars:
  log: "[]"
  n: 0
nodes:
  root: {type: sequence, children: [first, second, third, last]}
  first:
    type: action
    expr: |
      n = n + 1;
      log.push('first');
  second:
    type: condition   # reads the first one's state
    expr: >
      __STATE__first == 1
      && n > 0
    true_state: S
    false_state: F
  third:
    type: condition
    expr:
      __STATE__second == 1 &&
      __STATE__first == 1
    true_state: S
    false_state: R
  last:
    type: action
    expr: |-
      if (__STATE__third == 1)
        log.push('last');
