# doc: nothing yet
