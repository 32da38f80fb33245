# A small test shop (20 x 12 m): two shelves make three aisles; a backroom in the north-east.
id: test-shop-v1
name: Test shop
size: [20, 12]
floor: {color: "#d8d2c4", tile: 0.6}
walls:
  - {from: [0, 0], to: [20, 0], height: 3.0, thickness: 0.2}
  - {from: [20, 0], to: [20, 12], height: 3.0, thickness: 0.2}
  - {from: [20, 12], to: [0, 12], height: 3.0, thickness: 0.2}
  - {from: [0, 12], to: [0, 0], height: 3.0, thickness: 0.2}
  - {from: [15, 8], to: [15, 12], height: 3.0, thickness: 0.15}
zones:
  - {id: backroom, name: "the backroom", rect: [15, 8, 20, 12], floor: "#bfb8a8"}
furniture:
  - {id: shelf_1, kind: shelf, rect: [4, 3, 12, 4.2], height: 1.8, label: "Aisle 1"}
  - {id: shelf_2, kind: shelf, rect: [4, 6.6, 12, 7.8], height: 1.8, label: "Aisle 2"}
  - {id: till, kind: checkout, rect: [15.5, 1, 17.5, 2], height: 0.9}
  - {id: fridge_1, kind: fridge, rect: [0.4, 10.8, 3.4, 11.6], height: 2.0}
  - {id: plant_1, kind: plant, rect: [13, 10.5, 13.8, 11.3], height: 1.3}
  - {id: door_1, kind: door, rect: [15, 8.6, 15.15, 9.6]}
signs:
  - {text: "BACKROOM", at: [17.5, 8.3], height: 2.4, width: 2.0}
  - {text: "AISLE 1", at: [13.0, 3.6], height: 2.2, width: 1.2}
landmarks:
  - {id: backroom, name: "the backroom", at: [17.5, 10]}
map:
  places:
    w_south: [2, 1.5]
    w_mid: [2, 5.4]
    w_north: [2, 9.5]
    e_south: [13.5, 1.5]
    e_mid: [13.5, 5.4]
    e_north: [13.5, 9.5]
    backroom: {xy: [17.5, 10], name: "the backroom"}
    a_mid: [8, 5.4]
    a_south: [8, 1.5]
  edges:
    - [w_south, w_mid]
    - [w_mid, w_north]
    - [e_south, e_mid]
    - [e_mid, e_north]
    - [w_south, a_south]
    - [a_south, e_south]
    - [w_mid, a_mid]
    - [a_mid, e_mid]
    - [w_north, e_north]
    - [e_north, backroom]
