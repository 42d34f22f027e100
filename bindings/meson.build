# bindings: nothing yet
