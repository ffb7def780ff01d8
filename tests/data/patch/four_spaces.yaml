# Four spaces of indentation, block lists with the dash at the key's column.
nodes:
    # the root
    main:
        type: sequence
        children:
        - first    # at the key's column
        - second
        - third
    first:
        type: condition
        S: a = 1
        F: a = 2
        R: default
    second:
        type: skipper
        children:
        - inner_a
        # a comment between dashes
        - inner_b
    inner_a:
        type: action
        assign:
            a: 2
    inner_b:
        type: condition
        S: default
    third:
        type: selector
        children:
            - leaf_x   # an indented list
            - leaf_y
    leaf_x:
        type: condition
        S: __STATE__first = SUCCESS
        R: default
    leaf_y:
        type: action
        assign:
            a: 0
samples:
- {a: 1}
- {a: 2}
