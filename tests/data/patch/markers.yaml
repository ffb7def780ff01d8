# A document start marker, values on the line below their key, a flow list over
# two lines, a null, and no line end at the end of the file.
---
nodes:
  top:
    type: sequence
    children: [alpha,
               beta]   # over two lines
  alpha:
    type: condition
    S:
      x > 1
    color:
    R: default
  beta:
    type: selector
    children: [gamma]
  gamma:
    type: action
    assign:
      x: 1
samples:
  - x: 0
  - x: 2   # the last sample