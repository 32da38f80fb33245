# Benchmark v2's floor plan: v1's with the environment id -v2.
# Restaurant: a lattice of fifteen tables between aisles and walkways, a bar along the east
# wall, a kitchen behind a wall with three doors, and an entrance foyer joined to the dining
# room by two passages, one beside the piano.
# The `map` at the end is generated from `aisles` (cors bench regen restaurant).
id: restaurant-v2
name: Restaurant
size: [30, 26]
floor: {color: "#b98b5e", tile: 0}
walls:
  - {from: [0, 0], to: [30, 0], height: 3.0, thickness: 0.2}
  - {from: [30, 0], to: [30, 26], height: 3.0, thickness: 0.2}
  - {from: [30, 26], to: [0, 26], height: 3.0, thickness: 0.2}
  - {from: [0, 26], to: [0, 0], height: 3.0, thickness: 0.2}
  # the foyer wall, with passages at x = 7 and x = 19
  - {from: [0, 2.4], to: [6, 2.4], height: 2.4, thickness: 0.2}
  - {from: [8, 2.4], to: [18, 2.4], height: 2.4, thickness: 0.2}
  - {from: [20, 2.4], to: [30, 2.4], height: 2.4, thickness: 0.2}
  # the kitchen wall, with doors at x = 7, 15 and 23
  - {from: [0, 19], to: [6, 19], height: 3.0, thickness: 0.2}
  - {from: [8, 19], to: [14, 19], height: 3.0, thickness: 0.2}
  - {from: [16, 19], to: [22, 19], height: 3.0, thickness: 0.2}
  - {from: [24, 19], to: [30, 19], height: 3.0, thickness: 0.2}
zones:
  - {id: foyer, name: "the foyer", rect: [0, 0, 30, 2.4], floor: "#8c8c8c"}
  - {id: dining_room, name: "the dining room", rect: [0, 2.4, 30, 19], floor: "#b98b5e"}
  - {id: kitchen, name: "the kitchen", rect: [0, 19, 30, 26], floor: "#e6e6e6"}
furniture:
  - {id: table_1, kind: table, rect: [4.2, 5.2, 5.8, 6.8], height: 0.75, label: "table 1"}
  - {id: table_2, kind: table, rect: [8.2, 5.2, 9.8, 6.8], height: 0.75, label: "table 2"}
  - {id: table_3, kind: table, rect: [12.2, 5.2, 13.8, 6.8], height: 0.75, label: "table 3"}
  - {id: table_4, kind: table, rect: [16.2, 5.2, 17.8, 6.8], height: 0.75, label: "table 4"}
  - {id: table_5, kind: table, rect: [20.2, 5.2, 21.8, 6.8], height: 0.75, label: "table 5"}
  - {id: table_6, kind: table, rect: [4.2, 9.2, 5.8, 10.8], height: 0.75, label: "table 6"}
  - {id: table_7, kind: table, rect: [8.2, 9.2, 9.8, 10.8], height: 0.75, label: "table 7"}
  - {id: table_8, kind: table, rect: [12.2, 9.2, 13.8, 10.8], height: 0.75, label: "table 8"}
  - {id: table_9, kind: table, rect: [16.2, 9.2, 17.8, 10.8], height: 0.75, label: "table 9"}
  - {id: table_10, kind: table, rect: [20.2, 9.2, 21.8, 10.8], height: 0.75, label: "table 10"}
  - {id: table_11, kind: table, rect: [4.2, 13.2, 5.8, 14.8], height: 0.75, label: "table 11"}
  - {id: table_12, kind: table, rect: [8.2, 13.2, 9.8, 14.8], height: 0.75, label: "table 12"}
  - {id: table_13, kind: table, rect: [12.2, 13.2, 13.8, 14.8], height: 0.75, label: "table 13"}
  - {id: table_14, kind: table, rect: [16.2, 13.2, 17.8, 14.8], height: 0.75, label: "table 14"}
  - {id: table_15, kind: table, rect: [20.2, 13.2, 21.8, 14.8], height: 0.75, label: "table 15"}
  - {id: bar, kind: bar, rect: [25.5, 6.0, 27.0, 14.0], height: 1.1, label: "the bar"}
  - {id: bar_shelf, kind: cabinet, rect: [28.6, 5.0, 29.8, 15.0], height: 2.0, label: "the bottle shelf"}
  - {id: piano, kind: piano, rect: [3.6, 2.8, 5.6, 3.6], height: 1.2, label: "the piano"}
  - {id: plant_w, kind: plant, rect: [0.4, 17.0, 1.4, 18.0], height: 1.5}
  - {id: plant_e, kind: plant, rect: [28.4, 17.0, 29.4, 18.0], height: 1.5}
  - {id: cloak_rack, kind: cabinet, rect: [0.4, 0.2, 2.0, 0.6], height: 1.8, label: "the cloakroom"}
  - {id: host_desk, kind: desk, rect: [24.0, 0.2, 26.0, 0.6], height: 1.1, label: "the host desk"}
  - {id: front_door, kind: door, rect: [14.0, 0, 16.0, 0.2]}
  - {id: umbrella_stand, kind: cabinet, rect: [10.4, 0.2, 11.6, 0.6], height: 0.8, label: "the umbrella stand"}
  - {id: kitchen_door_1, kind: door, rect: [6, 18.9, 8, 19.1], label: "kitchen door 1"}
  - {id: kitchen_door_2, kind: door, rect: [14, 18.9, 16, 19.1], label: "kitchen door 2"}
  - {id: kitchen_door_3, kind: door, rect: [22, 18.9, 24, 19.1], label: "kitchen door 3"}
  - {id: kitchen_counter, kind: counter, rect: [1.0, 24.0, 29.0, 25.6], height: 0.9, label: "the kitchen counter"}
  - {id: pass, kind: counter, rect: [10.0, 22.8, 20.0, 23.4], height: 0.9, label: "the pass"}
  - {id: dish_rack, kind: cabinet, rect: [0.4, 20.0, 1.6, 23.6], height: 1.8, label: "the dish return"}
  - {id: cold_room, kind: fridge, rect: [28.4, 20.0, 29.6, 23.6], height: 2.2, label: "the cold room"}
signs:
  - {text: "KITCHEN", at: [15, 19.2], height: 2.3, width: 1.6}
  - {text: "BAR", at: [27.5, 10], height: 2.4, width: 1.0}
  - {text: "WELCOME", at: [15, 0.3], height: 2.2, width: 2.0}
landmarks:
  - {id: entrance, name: "the entrance", at: [15, 1.2]}
  - {id: cloakroom, name: "the cloakroom", at: [3, 1.2]}
  - {id: host_desk, name: "the host desk", at: [25, 1.2]}
  - {id: bar, name: "the bar", at: [23, 10]}
  - {id: kitchen, name: "the kitchen", at: [15, 22]}
  - {id: dish_return, name: "the dish return", at: [3, 22]}
  - {id: cold_room, name: "the cold room", at: [27, 22]}
  - {id: table_1, name: "table 1", at: [5, 4]}
  - {id: table_2, name: "table 2", at: [9, 4]}
  - {id: table_3, name: "table 3", at: [13, 4]}
  - {id: table_4, name: "table 4", at: [17, 4]}
  - {id: table_5, name: "table 5", at: [21, 4]}
  - {id: table_6, name: "table 6", at: [5, 8]}
  - {id: table_7, name: "table 7", at: [9, 8]}
  - {id: table_8, name: "table 8", at: [13, 8]}
  - {id: table_9, name: "table 9", at: [17, 8]}
  - {id: table_10, name: "table 10", at: [21, 8]}
  - {id: table_11, name: "table 11", at: [5, 12]}
  - {id: table_12, name: "table 12", at: [9, 12]}
  - {id: table_13, name: "table 13", at: [13, 12]}
  - {id: table_14, name: "table 14", at: [17, 12]}
  - {id: table_15, name: "table 15", at: [21, 12]}
aisles:
  - {name: "aisle A", from: [3, 4], to: [3, 16], stops: [6, 10, 14]}
  - {name: "aisle B", from: [7, 1.2], to: [7, 22], stops: [6, 10, 14, 19]}
  - {name: "aisle C", from: [11, 4], to: [11, 16], stops: [6, 10, 14]}
  - {name: "aisle D", from: [15, 4], to: [15, 22], stops: [6, 10, 14, 19]}
  - {name: "aisle E", from: [19, 1.2], to: [19, 16], stops: [6, 10, 14]}
  - {name: "aisle F", from: [23, 4], to: [23, 22], stops: [6, 10, 14, 19]}
  - {name: "the foyer", from: [3, 1.2], to: [25, 1.2], stops: [11, 15]}
  - {name: "the front walkway", from: [3, 4], to: [23, 4], stops: [5, 9, 13, 17, 21]}
  - {name: "walkway 2", from: [3, 8], to: [23, 8], stops: [5, 9, 13, 17, 21]}
  - {name: "walkway 3", from: [3, 12], to: [23, 12], stops: [5, 9, 13, 17, 21]}
  - {name: "the back walkway", from: [3, 16], to: [23, 16], stops: [5, 9, 13, 17, 21]}
  - {name: "the kitchen floor", from: [3, 22], to: [27, 22]}
map:
  places:
    cloakroom:
      xy: [3, 1.2]
      name: the cloakroom
    p070_012:
      xy: [7, 1.2]
      name: where aisle B meets the foyer
    p110_012:
      xy: [11, 1.2]
      name: the foyer by the umbrella stand
    entrance:
      xy: [15, 1.2]
      name: the entrance
    p190_012:
      xy: [19, 1.2]
      name: where aisle E meets the foyer
    host_desk:
      xy: [25, 1.2]
      name: the host desk
    p030_040:
      xy: [3, 4]
      name: where aisle A meets the front walkway
    table_1:
      xy: [5, 4]
      name: table 1
    p070_040:
      xy: [7, 4]
      name: where aisle B meets the front walkway
    table_2:
      xy: [9, 4]
      name: table 2
    p110_040:
      xy: [11, 4]
      name: where aisle C meets the front walkway
    table_3:
      xy: [13, 4]
      name: table 3
    p150_040:
      xy: [15, 4]
      name: where aisle D meets the front walkway
    table_4:
      xy: [17, 4]
      name: table 4
    p190_040:
      xy: [19, 4]
      name: where aisle E meets the front walkway
    table_5:
      xy: [21, 4]
      name: table 5
    p230_040:
      xy: [23, 4]
      name: where aisle F meets the front walkway
    p030_060:
      xy: [3, 6]
      name: aisle A by table 1
    p070_060:
      xy: [7, 6]
      name: aisle B by table 2
    p110_060:
      xy: [11, 6]
      name: aisle C by table 2
    p150_060:
      xy: [15, 6]
      name: aisle D by table 3
    p190_060:
      xy: [19, 6]
      name: aisle E by table 4
    p230_060:
      xy: [23, 6]
      name: aisle F by table 5
    p030_080:
      xy: [3, 8]
      name: where aisle A meets walkway 2
    table_6:
      xy: [5, 8]
      name: table 6
    p070_080:
      xy: [7, 8]
      name: where aisle B meets walkway 2
    table_7:
      xy: [9, 8]
      name: table 7
    p110_080:
      xy: [11, 8]
      name: where aisle C meets walkway 2
    table_8:
      xy: [13, 8]
      name: table 8
    p150_080:
      xy: [15, 8]
      name: where aisle D meets walkway 2
    table_9:
      xy: [17, 8]
      name: table 9
    p190_080:
      xy: [19, 8]
      name: where aisle E meets walkway 2
    table_10:
      xy: [21, 8]
      name: table 10
    p230_080:
      xy: [23, 8]
      name: where aisle F meets walkway 2
    p030_100:
      xy: [3, 10]
      name: aisle A by table 6
    p070_100:
      xy: [7, 10]
      name: aisle B by table 7
    p110_100:
      xy: [11, 10]
      name: aisle C by table 7
    p150_100:
      xy: [15, 10]
      name: aisle D by table 8
    p190_100:
      xy: [19, 10]
      name: aisle E by table 10
    bar:
      xy: [23, 10]
      name: the bar
    p030_120:
      xy: [3, 12]
      name: where aisle A meets walkway 3
    table_11:
      xy: [5, 12]
      name: table 11
    p070_120:
      xy: [7, 12]
      name: where aisle B meets walkway 3
    table_12:
      xy: [9, 12]
      name: table 12
    p110_120:
      xy: [11, 12]
      name: where aisle C meets walkway 3
    table_13:
      xy: [13, 12]
      name: table 13
    p150_120:
      xy: [15, 12]
      name: where aisle D meets walkway 3
    table_14:
      xy: [17, 12]
      name: table 14
    p190_120:
      xy: [19, 12]
      name: where aisle E meets walkway 3
    table_15:
      xy: [21, 12]
      name: table 15
    p230_120:
      xy: [23, 12]
      name: where aisle F meets walkway 3
    p030_140:
      xy: [3, 14]
      name: aisle A by table 11
    p070_140:
      xy: [7, 14]
      name: aisle B by table 12
    p110_140:
      xy: [11, 14]
      name: aisle C by table 12
    p150_140:
      xy: [15, 14]
      name: aisle D by table 13
    p190_140:
      xy: [19, 14]
      name: aisle E by table 14
    p230_140:
      xy: [23, 14]
      name: aisle F by table 15
    p030_160:
      xy: [3, 16]
      name: where aisle A meets the back walkway
    p050_160:
      xy: [5, 16]
      name: the back walkway by table 11
    p070_160:
      xy: [7, 16]
      name: where aisle B meets the back walkway
    p090_160:
      xy: [9, 16]
      name: the back walkway by table 12
    p110_160:
      xy: [11, 16]
      name: where aisle C meets the back walkway
    p130_160:
      xy: [13, 16]
      name: the back walkway by table 13
    p150_160:
      xy: [15, 16]
      name: where aisle D meets the back walkway
    p170_160:
      xy: [17, 16]
      name: the back walkway by table 14
    p190_160:
      xy: [19, 16]
      name: where aisle E meets the back walkway
    p210_160:
      xy: [21, 16]
      name: the back walkway by table 15
    p230_160:
      xy: [23, 16]
      name: where aisle F meets the back walkway
    p070_190:
      xy: [7, 19]
      name: aisle B by kitchen door 1
    p150_190:
      xy: [15, 19]
      name: aisle D by kitchen door 2
    p230_190:
      xy: [23, 19]
      name: aisle F by kitchen door 3
    dish_return:
      xy: [3, 22]
      name: the dish return
    p070_220:
      xy: [7, 22]
      name: where aisle B meets the kitchen floor
    kitchen:
      xy: [15, 22]
      name: the kitchen
    p230_220:
      xy: [23, 22]
      name: where aisle F meets the kitchen floor
    cold_room:
      xy: [27, 22]
      name: the cold room
  edges:
  - [bar, p230_080]
  - [bar, p230_120]
  - [cloakroom, p070_012]
  - [cold_room, p230_220]
  - [dish_return, p070_220]
  - [entrance, p110_012]
  - [entrance, p190_012]
  - [host_desk, p190_012]
  - [kitchen, p070_220]
  - [kitchen, p150_190]
  - [kitchen, p230_220]
  - [p030_040, p030_060]
  - [p030_040, table_1]
  - [p030_060, p030_080]
  - [p030_080, p030_100]
  - [p030_080, table_6]
  - [p030_100, p030_120]
  - [p030_120, p030_140]
  - [p030_120, table_11]
  - [p030_140, p030_160]
  - [p030_160, p050_160]
  - [p050_160, p070_160]
  - [p070_012, p070_040]
  - [p070_012, p110_012]
  - [p070_040, p070_060]
  - [p070_040, table_1]
  - [p070_040, table_2]
  - [p070_060, p070_080]
  - [p070_080, p070_100]
  - [p070_080, table_6]
  - [p070_080, table_7]
  - [p070_100, p070_120]
  - [p070_120, p070_140]
  - [p070_120, table_11]
  - [p070_120, table_12]
  - [p070_140, p070_160]
  - [p070_160, p070_190]
  - [p070_160, p090_160]
  - [p070_190, p070_220]
  - [p090_160, p110_160]
  - [p110_040, p110_060]
  - [p110_040, table_2]
  - [p110_040, table_3]
  - [p110_060, p110_080]
  - [p110_080, p110_100]
  - [p110_080, table_7]
  - [p110_080, table_8]
  - [p110_100, p110_120]
  - [p110_120, p110_140]
  - [p110_120, table_12]
  - [p110_120, table_13]
  - [p110_140, p110_160]
  - [p110_160, p130_160]
  - [p130_160, p150_160]
  - [p150_040, p150_060]
  - [p150_040, table_3]
  - [p150_040, table_4]
  - [p150_060, p150_080]
  - [p150_080, p150_100]
  - [p150_080, table_8]
  - [p150_080, table_9]
  - [p150_100, p150_120]
  - [p150_120, p150_140]
  - [p150_120, table_13]
  - [p150_120, table_14]
  - [p150_140, p150_160]
  - [p150_160, p150_190]
  - [p150_160, p170_160]
  - [p170_160, p190_160]
  - [p190_012, p190_040]
  - [p190_040, p190_060]
  - [p190_040, table_4]
  - [p190_040, table_5]
  - [p190_060, p190_080]
  - [p190_080, p190_100]
  - [p190_080, table_10]
  - [p190_080, table_9]
  - [p190_100, p190_120]
  - [p190_120, p190_140]
  - [p190_120, table_14]
  - [p190_120, table_15]
  - [p190_140, p190_160]
  - [p190_160, p210_160]
  - [p210_160, p230_160]
  - [p230_040, p230_060]
  - [p230_040, table_5]
  - [p230_060, p230_080]
  - [p230_080, table_10]
  - [p230_120, p230_140]
  - [p230_120, table_15]
  - [p230_140, p230_160]
  - [p230_160, p230_190]
  - [p230_190, p230_220]
