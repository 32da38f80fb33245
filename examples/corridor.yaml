# A corridor choice: the short aisle is wet; the long way round passes a floor sticker.
#   cors plan examples/corridor.yaml --start entrance --goal backroom --ranking "wet > len > sticker"
# takes the long way; "len > wet = sticker" crosses the wet floor.
name: corridor choice
places:
  entrance: {xy: [0, 0], name: entrance}
  aisle: [10, 0]
  backroom: {xy: [20, 0], name: backroom}
  front_left: [0, 8]
  front_mid: [10, 8]
  front_right: [20, 8]
edges:
  - [entrance, aisle]
  - [aisle, backroom]
  - [entrance, front_left]
  - [front_left, front_mid]
  - [front_mid, front_right]
  - [front_right, backroom]
regions:
  wet:
    rect: [13, -1.5, 15, 1.5]
    text: "Water covers the tiles across the aisle; a mop bucket stands beside the shelf."
  sticker:
    rect: [4, 7, 5, 9]
    text: "A round sale sticker is printed on the floor tiles."
