# Supermarket: seven parallel aisles (unevenly spaced, so no two detours tie) between shelves, front / centre / back cross aisles,
# two checkout lanes and an entrance gate to the front strip, and a backroom with three doors.
# The `map` at the end is generated from `aisles` (cors bench regen supermarket --benchmark v1).
id: supermarket-v1
name: Supermarket
size: [38, 32]
floor: {color: "#d8d2c4", tile: 0.6}
walls:
  - {from: [0, 0], to: [38, 0], height: 3.0, thickness: 0.2}
  - {from: [38, 0], to: [38, 32], height: 3.0, thickness: 0.2}
  - {from: [38, 32], to: [0, 32], height: 3.0, thickness: 0.2}
  - {from: [0, 32], to: [0, 0], height: 3.0, thickness: 0.2}
  # the backroom wall, with doors at x = 8.5, 19 and 28.5
  - {from: [0, 26], to: [7.3, 26], height: 3.0, thickness: 0.2}
  - {from: [9.7, 26], to: [17.8, 26], height: 3.0, thickness: 0.2}
  - {from: [20.2, 26], to: [27.3, 26], height: 3.0, thickness: 0.2}
  - {from: [29.7, 26], to: [38, 26], height: 3.0, thickness: 0.2}
zones:
  - {id: sales_floor, name: "the sales floor", rect: [0, 4.6, 38, 26], floor: "#d8d2c4"}
  - {id: front, name: "the front of the store", rect: [0, 0, 38, 4.6], floor: "#cfc8b8"}
  - {id: backroom, name: "the backroom", rect: [0, 26, 38, 32], floor: "#bfb8a8"}
furniture:
  # wall shelves
  - {id: shelf_w, kind: shelf, rect: [0.4, 7.5, 2.0, 22.5], height: 1.8, label: "the bakery shelves"}
  - {id: shelf_e, kind: shelf, rect: [35.5, 7.5, 37.6, 22.5], height: 1.8, label: "the freezers"}
  # island shelves, front half (y 7.5..13.5) and back half (y 16.5..22.5)
  - {id: shelf_1a, kind: shelf, rect: [5.5, 7.5, 7.0, 13.5], height: 1.8, label: "the cereal shelves"}
  - {id: shelf_1b, kind: shelf, rect: [5.5, 16.5, 7.0, 22.5], height: 1.8, label: "the tea and coffee shelves"}
  - {id: shelf_2a, kind: shelf, rect: [10.0, 7.5, 12.0, 13.5], height: 1.8, label: "the pasta shelves"}
  - {id: shelf_2b, kind: shelf, rect: [10.0, 16.5, 12.0, 22.5], height: 1.8, label: "the rice shelves"}
  - {id: shelf_3a, kind: shelf, rect: [15.0, 7.5, 17.5, 13.5], height: 1.8, label: "the tinned food shelves"}
  - {id: shelf_3b, kind: shelf, rect: [15.0, 16.5, 17.5, 22.5], height: 1.8, label: "the sauce shelves"}
  - {id: shelf_4a, kind: shelf, rect: [20.5, 7.5, 22.5, 13.5], height: 1.8, label: "the snack shelves"}
  - {id: shelf_4b, kind: shelf, rect: [20.5, 16.5, 22.5, 22.5], height: 1.8, label: "the sweets shelves"}
  - {id: shelf_5a, kind: shelf, rect: [25.5, 7.5, 27.0, 13.5], height: 1.8, label: "the drinks shelves"}
  - {id: shelf_5b, kind: shelf, rect: [25.5, 16.5, 27.0, 22.5], height: 1.8, label: "the wine shelves"}
  - {id: shelf_6a, kind: shelf, rect: [30.0, 7.5, 32.5, 13.5], height: 1.8, label: "the cleaning products"}
  - {id: shelf_6b, kind: shelf, rect: [30.0, 16.5, 32.5, 22.5], height: 1.8, label: "the paper goods"}
  # the front: checkouts and low display shelves between the front strip and the sales floor
  - {id: display_w, kind: shelf, rect: [0.4, 2.6, 5.8, 3.6], height: 1.0, label: "the flower stand"}
  - {id: checkout_1_till, kind: checkout, rect: [5.8, 2.0, 7.3, 4.4], height: 0.9}
  - {id: checkout_2_till, kind: checkout, rect: [9.7, 2.0, 12.3, 4.4], height: 0.9}
  - {id: checkout_2_pack, kind: counter, rect: [14.7, 2.0, 16.0, 4.4], height: 0.9}
  - {id: display_e1, kind: shelf, rect: [16.0, 2.6, 21.5, 3.6], height: 1.0, label: "the newspaper stand"}
  - {id: display_e2, kind: shelf, rect: [21.5, 2.6, 26.3, 3.6], height: 1.0, label: "the magazine rack"}
  - {id: display_e3, kind: shelf, rect: [26.3, 2.6, 32.6, 3.6], height: 1.0, label: "the lottery kiosk"}
  - {id: gate_post, kind: cabinet, rect: [35.4, 2.4, 37.6, 4.4], height: 1.2, label: "the customer service desk"}
  - {id: entrance_door, kind: door, rect: [32.8, 0, 35.2, 0.3]}
  # the backroom
  - {id: door_1, kind: door, rect: [7.3, 25.9, 9.7, 26.1], label: "backroom door 1"}
  - {id: door_2, kind: door, rect: [17.8, 25.9, 20.2, 26.1], label: "backroom door 2"}
  - {id: door_3, kind: door, rect: [27.3, 25.9, 29.7, 26.1], label: "backroom door 3"}
  - {id: cold_store, kind: fridge, rect: [0.4, 27.0, 2.4, 31.6], height: 2.2, label: "the cold store"}
  - {id: racks_1, kind: shelf, rect: [5.0, 30.8, 16.0, 31.7], height: 2.2, label: "the drinks racks"}
  - {id: racks_2, kind: shelf, rect: [16.0, 30.8, 22.0, 31.7], height: 2.2, label: "the dry goods racks"}
  - {id: racks_3, kind: shelf, rect: [22.0, 30.8, 33.0, 31.7], height: 2.2, label: "the pallet racks"}
  - {id: dock_table, kind: table, rect: [35.6, 27.4, 37.6, 30.6], height: 0.9, label: "the loading dock"}
signs:
  - {text: "BACKROOM", at: [19, 26.2], height: 2.4, width: 2.0}
  - {text: "CHECKOUT 1", at: [6.5, 3.2], height: 2.0, width: 1.2}
  - {text: "CHECKOUT 2", at: [11.0, 3.2], height: 2.0, width: 1.2}
  - {text: "ENTRANCE", at: [34, 0.4], height: 2.4, width: 1.6}
landmarks:
  - {id: entrance, name: "the entrance", at: [34, 1.2]}
  - {id: checkout_1, name: "checkout 1", at: [8.5, 3.2]}
  - {id: checkout_2, name: "checkout 2", at: [13.5, 3.2]}
  - {id: backroom, name: "the backroom", at: [19, 29]}
  - {id: cold_store, name: "the cold store", at: [4, 29]}
  - {id: loading_dock, name: "the loading dock", at: [34, 29]}
  - {id: bakery, name: "the bakery shelves", at: [4, 10.5]}
  - {id: freezers, name: "the freezers", at: [34, 19.5]}
aisles:
  - {name: "aisle 1", from: [4, 6], to: [4, 24], stops: [10.5, 19.5]}
  - {name: "aisle 2", from: [8.5, 1.2], to: [8.5, 29], stops: [3.2, 10.5, 19.5, 26]}
  - {name: "aisle 3", from: [13.5, 1.2], to: [13.5, 24], stops: [3.2, 10.5, 19.5]}
  - {name: "aisle 4", from: [19, 6], to: [19, 29], stops: [10.5, 19.5, 26]}
  - {name: "aisle 5", from: [24, 6], to: [24, 24], stops: [10.5, 19.5]}
  - {name: "aisle 6", from: [28.5, 6], to: [28.5, 29], stops: [10.5, 19.5, 26]}
  - {name: "aisle 7", from: [34, 1.2], to: [34, 24], stops: [10.5, 19.5]}
  - {name: "the front strip", from: [8.5, 1.2], to: [34, 1.2], stops: [19, 24, 28.5]}
  - {name: "the front aisle", from: [4, 6], to: [34, 6]}
  - {name: "the centre aisle", from: [4, 15], to: [34, 15]}
  - {name: "the back aisle", from: [4, 24], to: [34, 24]}
  - {name: "the backroom passage", from: [4, 29], to: [34, 29], stops: [13.5, 24]}
map:
  places:
    p085_012:
      xy: [8.5, 1.2]
      name: where aisle 2 meets the front strip
    p135_012:
      xy: [13.5, 1.2]
      name: where aisle 3 meets the front strip
    p190_012:
      xy: [19, 1.2]
      name: the front strip by the newspaper stand
    p240_012:
      xy: [24, 1.2]
      name: the front strip by the magazine rack
    p285_012:
      xy: [28.5, 1.2]
      name: the front strip by the lottery kiosk
    entrance:
      xy: [34, 1.2]
      name: the entrance
    checkout_1:
      xy: [8.5, 3.2]
      name: checkout 1
    checkout_2:
      xy: [13.5, 3.2]
      name: checkout 2
    p040_060:
      xy: [4, 6]
      name: where aisle 1 meets the front aisle
    p085_060:
      xy: [8.5, 6]
      name: where aisle 2 meets the front aisle
    p135_060:
      xy: [13.5, 6]
      name: where aisle 3 meets the front aisle
    p190_060:
      xy: [19, 6]
      name: where aisle 4 meets the front aisle
    p240_060:
      xy: [24, 6]
      name: where aisle 5 meets the front aisle
    p285_060:
      xy: [28.5, 6]
      name: where aisle 6 meets the front aisle
    p340_060:
      xy: [34, 6]
      name: where aisle 7 meets the front aisle
    bakery:
      xy: [4, 10.5]
      name: the bakery shelves
    p085_105:
      xy: [8.5, 10.5]
      name: aisle 2 by the cereal shelves
    p135_105:
      xy: [13.5, 10.5]
      name: aisle 3 by the pasta shelves
    p190_105:
      xy: [19, 10.5]
      name: aisle 4 by the snack shelves
    p240_105:
      xy: [24, 10.5]
      name: aisle 5 by the drinks shelves
    p285_105:
      xy: [28.5, 10.5]
      name: aisle 6 by the cleaning products
    p340_105:
      xy: [34, 10.5]
      name: aisle 7 by the cleaning products
    p040_150:
      xy: [4, 15]
      name: where aisle 1 meets the centre aisle
    p085_150:
      xy: [8.5, 15]
      name: where aisle 2 meets the centre aisle
    p135_150:
      xy: [13.5, 15]
      name: where aisle 3 meets the centre aisle
    p190_150:
      xy: [19, 15]
      name: where aisle 4 meets the centre aisle
    p240_150:
      xy: [24, 15]
      name: where aisle 5 meets the centre aisle
    p285_150:
      xy: [28.5, 15]
      name: where aisle 6 meets the centre aisle
    p340_150:
      xy: [34, 15]
      name: where aisle 7 meets the centre aisle
    p040_195:
      xy: [4, 19.5]
      name: aisle 1 by the tea and coffee shelves
    p085_195:
      xy: [8.5, 19.5]
      name: aisle 2 by the rice shelves
    p135_195:
      xy: [13.5, 19.5]
      name: aisle 3 by the rice shelves
    p190_195:
      xy: [19, 19.5]
      name: aisle 4 by the sauce shelves
    p240_195:
      xy: [24, 19.5]
      name: aisle 5 by the sweets shelves
    p285_195:
      xy: [28.5, 19.5]
      name: aisle 6 by the paper goods
    freezers:
      xy: [34, 19.5]
      name: the freezers
    p040_240:
      xy: [4, 24]
      name: where aisle 1 meets the back aisle
    p085_240:
      xy: [8.5, 24]
      name: where aisle 2 meets the back aisle
    p135_240:
      xy: [13.5, 24]
      name: where aisle 3 meets the back aisle
    p190_240:
      xy: [19, 24]
      name: where aisle 4 meets the back aisle
    p240_240:
      xy: [24, 24]
      name: where aisle 5 meets the back aisle
    p285_240:
      xy: [28.5, 24]
      name: where aisle 6 meets the back aisle
    p340_240:
      xy: [34, 24]
      name: where aisle 7 meets the back aisle
    p085_260:
      xy: [8.5, 26]
      name: aisle 2 by backroom door 1
    p190_260:
      xy: [19, 26]
      name: aisle 4 by backroom door 2
    p285_260:
      xy: [28.5, 26]
      name: aisle 6 by backroom door 3
    cold_store:
      xy: [4, 29]
      name: the cold store
    p085_290:
      xy: [8.5, 29]
      name: where aisle 2 meets the backroom passage
    p135_290:
      xy: [13.5, 29]
      name: the backroom passage by the drinks racks
    backroom:
      xy: [19, 29]
      name: the backroom
    p240_290:
      xy: [24, 29]
      name: the backroom passage by the pallet racks
    p285_290:
      xy: [28.5, 29]
      name: where aisle 6 meets the backroom passage
    loading_dock:
      xy: [34, 29]
      name: the loading dock
  edges:
  - [backroom, p135_290]
  - [backroom, p190_260]
  - [backroom, p240_290]
  - [bakery, p040_060]
  - [bakery, p040_150]
  - [checkout_1, p085_012]
  - [checkout_1, p085_060]
  - [checkout_2, p135_012]
  - [checkout_2, p135_060]
  - [cold_store, p085_290]
  - [entrance, p285_012]
  - [entrance, p340_060]
  - [freezers, p340_150]
  - [freezers, p340_240]
  - [loading_dock, p285_290]
  - [p040_060, p085_060]
  - [p040_150, p040_195]
  - [p040_150, p085_150]
  - [p040_195, p040_240]
  - [p040_240, p085_240]
  - [p085_012, p135_012]
  - [p085_060, p085_105]
  - [p085_060, p135_060]
  - [p085_105, p085_150]
  - [p085_150, p085_195]
  - [p085_150, p135_150]
  - [p085_195, p085_240]
  - [p085_240, p085_260]
  - [p085_240, p135_240]
  - [p085_260, p085_290]
  - [p085_290, p135_290]
  - [p135_012, p190_012]
  - [p135_060, p135_105]
  - [p135_060, p190_060]
  - [p135_105, p135_150]
  - [p135_150, p135_195]
  - [p135_150, p190_150]
  - [p135_195, p135_240]
  - [p135_240, p190_240]
  - [p190_012, p240_012]
  - [p190_060, p190_105]
  - [p190_060, p240_060]
  - [p190_105, p190_150]
  - [p190_150, p190_195]
  - [p190_150, p240_150]
  - [p190_195, p190_240]
  - [p190_240, p190_260]
  - [p190_240, p240_240]
  - [p240_012, p285_012]
  - [p240_060, p240_105]
  - [p240_060, p285_060]
  - [p240_105, p240_150]
  - [p240_150, p240_195]
  - [p240_150, p285_150]
  - [p240_195, p240_240]
  - [p240_240, p285_240]
  - [p240_290, p285_290]
  - [p285_060, p285_105]
  - [p285_060, p340_060]
  - [p285_105, p285_150]
  - [p285_150, p285_195]
  - [p285_150, p340_150]
  - [p285_195, p285_240]
  - [p285_240, p285_260]
  - [p285_240, p340_240]
  - [p285_260, p285_290]
  - [p340_060, p340_105]
  - [p340_105, p340_150]
