# Blank lines between the nodes, as ABTM-1's files have them.

vars:
  count: 0

  limit: 3

root: loop   # the rest is spare

nodes:

  loop:
    type: sequence
    children: [below, inc]

  below:
    type: condition
    S: count < limit
    F: default

  inc:
    type: action
    assign:
      count: count + 1


  spare:
    type: condition
    S: default

