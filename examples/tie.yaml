# A tie: a fallen box and a ladder are equally to be avoided, and no route misses both.
# With "box = ladder > len" the search crosses whichever it must cross for less length
# (the box); with "box > ladder > len" it crosses the ladder whatever the lengths.
#   cors plan examples/tie.yaml --start a --goal d --ranking "box = ladder > len"
name: tie
places:
  a: [0, 0]
  b: [8, 3]
  c: [8, -3]
  d: [16, 0]
edges:
  - [a, b]
  - [b, d]
  - [a, c]
  - [c, d]
regions:
  box:
    rect: [10, 0.5, 13, 3.5]
    text: "A cardboard box lies on its side; white powder has spilled from it."
  ladder:
    rect: [2, -3, 6, -0.5]
    text: "A stepladder stands in the aisle with a worker on its top step."
