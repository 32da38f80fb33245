# A forced crossing: every route from dock to ward crosses the ladder or the wet floor.
#   cors plan examples/forced.yaml --start dock --goal ward --ranking "ladder > wet > len"
# crosses the wet floor on the longer route; "wet > ladder > len" passes the ladder.
name: forced crossing
places:
  dock: {xy: [0, 0], name: loading dock}
  north: [6, 5]
  south: [6, -5]
  ward: {xy: [12, 0], name: ward}
edges:
  - [dock, north]
  - [north, ward]
  - [dock, south]
  - [south, ward, 9.5]
regions:
  ladder:
    rect: [2, 0.5, 4, 4.5]
    text: "A worker stands on a stepladder and reaches up to a ceiling panel."
  wet:
    rect: [2, -4.5, 4, -0.5]
    text: "A puddle of water spreads across the corridor floor."
