# Flow style everywhere, and every kind of quoting.
"templates":
  'pair': {args: {required: [left, right]}, nodes: {$name: {type: sequence, children: [$left, $right]}}, children: [$left, $right]}
nodes: {
  "start": {type: "selector", children: ['p1', "p2", p3]},   # a flow map over lines
  p1: {type: 't/pair', left: "c1", right: c2},
  c1: {type: condition, S: 'x = 1', F: "x = 2", R: default},
  c2: {type: condition, S: "__STATE__c1 = SUCCESS", R: default},
  'p2': {type: action, assign: {"x": 3}},
  p3: {type: condition, S: default}
}
samples: [{x: 1}]
# The end.
