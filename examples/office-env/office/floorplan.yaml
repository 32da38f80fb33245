# An open-plan office: four north-south aisles between banks of desks (8, 10 and 12 m
# apart), a south, a middle and a north walkway; a lobby with the reception desk behind a
# wall with three passages; on the north side a quiet room (two doors), a meeting room and
# a kitchenette. The `map` at the end is generated from `aisles`
# (cors bench regen --data DIR).
id: office-v2
name: Office
size: [36, 26]
floor: {color: "#8d8f93", tile: 0}     # grey carpet: plain, no tiles
walls:
  - {from: [0, 0], to: [36, 0], height: 3.0, thickness: 0.2}
  - {from: [36, 0], to: [36, 26], height: 3.0, thickness: 0.2}
  - {from: [36, 26], to: [0, 26], height: 3.0, thickness: 0.2}
  - {from: [0, 26], to: [0, 0], height: 3.0, thickness: 0.2}
  # the lobby wall, with passages at x = 7, 16 and 27
  - {from: [0, 3.6], to: [6, 3.6], height: 3.0, thickness: 0.2}
  - {from: [8, 3.6], to: [15, 3.6], height: 3.0, thickness: 0.2}
  - {from: [17, 3.6], to: [26, 3.6], height: 3.0, thickness: 0.2}
  - {from: [28, 3.6], to: [36, 3.6], height: 3.0, thickness: 0.2}
  # the north rooms' wall, with doors at x = 3 and 8 (quiet room), 19 (meeting room), 29 (kitchenette)
  - {from: [0, 19.4], to: [2, 19.4], height: 3.0, thickness: 0.2}
  - {from: [4, 19.4], to: [7, 19.4], height: 3.0, thickness: 0.2}
  - {from: [9, 19.4], to: [18, 19.4], height: 3.0, thickness: 0.2}
  - {from: [20, 19.4], to: [28, 19.4], height: 3.0, thickness: 0.2}
  - {from: [30, 19.4], to: [36, 19.4], height: 3.0, thickness: 0.2}
  - {from: [13, 19.4], to: [13, 26], height: 3.0, thickness: 0.2}
  - {from: [25, 19.4], to: [25, 26], height: 3.0, thickness: 0.2}
zones:
  - {id: lobby, name: "the lobby", rect: [0, 0, 36, 3.6], floor: "#b9b2a6"}
  - {id: open_plan, name: "the open-plan floor", rect: [0, 3.6, 36, 19.4], floor: "#8d8f93"}
  - {id: quiet_room, name: "the quiet room", rect: [0, 19.4, 13, 26], floor: "#a9b7a3"}
  - {id: meeting_room, name: "the meeting room", rect: [13, 19.4, 25, 26], floor: "#b8c0cc"}
  - {id: kitchenette, name: "the kitchenette", rect: [25, 19.4, 36, 26], floor: "#e2ddd2"}
furniture:
  # banks of desks between the aisles and walkways
  - {id: desks_sw, kind: desk, rect: [4.4, 6.2, 9.6, 9.1], height: 0.75, label: "the accounts desks"}
  - {id: desks_nw, kind: desk, rect: [4.4, 11.9, 9.6, 16.4], height: 0.75, label: "the design desks"}
  - {id: desks_s, kind: desk, rect: [12.4, 6.2, 16.4, 9.1], height: 0.75, label: "the sales desks"}
  - {id: printer, kind: printer, rect: [17.6, 8.6, 18.8, 9.4], height: 1.0, label: "the printer"}
  - {id: desks_n, kind: desk, rect: [12.4, 11.9, 19.6, 13.2], height: 0.75, label: "the support desks"}
  - {id: sofa_breakout, kind: sofa, rect: [13.0, 15.2, 15.4, 16.1], height: 0.85, label: "the breakout sofa"}
  - {id: plant_breakout, kind: plant, rect: [18.4, 15.4, 19.4, 16.4], height: 1.4}
  - {id: desks_se, kind: desk, rect: [22.4, 6.2, 31.6, 9.1], height: 0.75, label: "the engineering desks"}
  - {id: desks_ne, kind: desk, rect: [22.4, 11.9, 31.6, 16.4], height: 0.75, label: "the product desks"}
  - {id: partition_e, kind: partition, rect: [34.6, 6.0, 34.8, 16.4], height: 1.6}
  - {id: cabinets_e, kind: cabinet, rect: [35.2, 6.0, 35.8, 16.4], height: 1.9, label: "the filing cabinets"}
  # the lobby
  - {id: reception, kind: gate_desk, rect: [20.0, 0.3, 23.0, 0.7], height: 1.05, label: "the reception desk"}
  - {id: lobby_sofa, kind: sofa, rect: [2.0, 0.2, 4.4, 0.8], height: 0.85, label: "the lobby sofa"}
  - {id: lobby_plant, kind: plant, rect: [33.6, 0.4, 34.6, 1.4], height: 1.4, label: "the lobby palm"}
  - {id: umbrella_stand, kind: cabinet, rect: [12.8, 0.2, 14.2, 0.6], height: 0.9, label: "the umbrella stand"}
  - {id: main_door, kind: door, rect: [15, 0, 17, 0.2]}
  # the north rooms
  - {id: quiet_sofa, kind: sofa, rect: [9.4, 24.6, 11.8, 25.5], height: 0.85, label: "the quiet room sofa"}
  - {id: meeting_table, kind: table, rect: [15.6, 23.8, 22.4, 25.2], height: 0.75, label: "the meeting table"}
  - {id: kitchen_counter, kind: counter, rect: [26.0, 24.8, 35.6, 25.6], height: 0.9, label: "the kitchen counter"}
  - {id: fridge, kind: fridge, rect: [34.6, 20.0, 35.6, 20.8], height: 1.8, label: "the fridge"}
  - {id: quiet_door_1, kind: door, rect: [2, 19.3, 4, 19.5]}
  - {id: quiet_door_2, kind: door, rect: [7, 19.3, 9, 19.5]}
  - {id: meeting_door, kind: door, rect: [18, 19.3, 20, 19.5]}
  - {id: kitchen_door, kind: door, rect: [28, 19.3, 30, 19.5]}
signs:
  - {text: "QUIET ROOM", at: [5.5, 19.6], height: 2.4, width: 1.8}
  - {text: "MEETING ROOM", at: [19, 19.6], height: 2.4, width: 2.0}
  - {text: "KITCHEN", at: [29, 19.6], height: 2.4, width: 1.4}
  - {text: "RECEPTION", at: [21.5, 0.2], height: 2.2, width: 1.8}
landmarks:
  - {id: entrance, name: "the entrance", at: [16, 1.3]}
  - {id: reception, name: "the reception desk", at: [21.5, 1.3]}
  - {id: printer, name: "the printer", at: [18, 10.5]}
  - {id: quiet_room, name: "the quiet room", at: [5.5, 22.5]}
  - {id: meeting_room, name: "the meeting room", at: [19, 22.5]}
  - {id: kitchenette, name: "the kitchenette", at: [31, 22.5]}
aisles:
  - {name: "the south walkway", from: [1.5, 4.8], to: [34, 4.8]}
  - {name: "the middle walkway", from: [3, 10.5], to: [33, 10.5], stops: [7, 18, 27]}
  - {name: "the north walkway", from: [1.5, 17.8], to: [34, 17.8]}
  - {name: "the west aisle", from: [3, 4.8], to: [3, 17.8], stops: [7.5, 14.5]}
  - {name: "aisle 2", from: [11, 4.8], to: [11, 17.8], stops: [7.5]}
  - {name: "aisle 3", from: [21, 4.8], to: [21, 17.8], stops: [7.5, 14.5]}
  - {name: "the east aisle", from: [33, 4.8], to: [33, 17.8], stops: [7.5, 14.5]}
  - {name: "the lobby", from: [3, 1.3], to: [33, 1.3], stops: [13.5, 21.5]}
  - {name: "the west passage", from: [7, 1.3], to: [7, 4.8]}
  - {name: "the middle passage", from: [16, 1.3], to: [16, 4.8]}
  - {name: "the east passage", from: [27, 1.3], to: [27, 4.8]}
  - {name: "the first door of the quiet room", from: [3, 17.8], to: [3, 22.5]}
  - {name: "the second door of the quiet room", from: [8, 17.8], to: [8, 22.5]}
  - {name: "the meeting room door", from: [19, 17.8], to: [19, 22.5]}
  - {name: "the kitchenette door", from: [29, 17.8], to: [29, 22.5]}
  - {name: "the quiet room", from: [1.5, 22.5], to: [11.5, 22.5], stops: [5.5]}
  - {name: "the kitchenette", from: [26.5, 22.5], to: [33.5, 22.5], stops: [31]}
map:
  places:
    p030_013:
      xy: [3, 1.3]
      name: the lobby by the lobby sofa
    p070_013:
      xy: [7, 1.3]
      name: where the lobby meets the west passage
    p135_013:
      xy: [13.5, 1.3]
      name: the lobby by the umbrella stand
    entrance:
      xy: [16, 1.3]
      name: the entrance
    reception:
      xy: [21.5, 1.3]
      name: the reception desk
    p270_013:
      xy: [27, 1.3]
      name: where the lobby meets the east passage
    p330_013:
      xy: [33, 1.3]
      name: the lobby by the lobby palm
    p015_048:
      xy: [1.5, 4.8]
      name: the south walkway by the accounts desks
    p030_048:
      xy: [3, 4.8]
      name: where the south walkway meets the west aisle
    p070_048:
      xy: [7, 4.8]
      name: where the south walkway meets the west passage
    p110_048:
      xy: [11, 4.8]
      name: where the south walkway meets aisle 2
    p160_048:
      xy: [16, 4.8]
      name: where the south walkway meets the middle passage
    p210_048:
      xy: [21, 4.8]
      name: where the south walkway meets aisle 3
    p270_048:
      xy: [27, 4.8]
      name: where the south walkway meets the east passage
    p330_048:
      xy: [33, 4.8]
      name: where the south walkway meets the east aisle
    p340_048:
      xy: [34, 4.8]
      name: the south walkway by the filing cabinets
    p030_075:
      xy: [3, 7.5]
      name: the west aisle by the accounts desks
    p110_075:
      xy: [11, 7.5]
      name: aisle 2 by the accounts desks
    p210_075:
      xy: [21, 7.5]
      name: aisle 3 by the engineering desks
    p330_075:
      xy: [33, 7.5]
      name: the east aisle by the engineering desks
    p030_105:
      xy: [3, 10.5]
      name: where the middle walkway meets the west aisle
    p070_105:
      xy: [7, 10.5]
      name: the middle walkway by the accounts desks
    p110_105:
      xy: [11, 10.5]
      name: where the middle walkway meets aisle 2
    printer:
      xy: [18, 10.5]
      name: the printer
    p210_105:
      xy: [21, 10.5]
      name: where the middle walkway meets aisle 3
    p270_105:
      xy: [27, 10.5]
      name: the middle walkway by the engineering desks
    p330_105:
      xy: [33, 10.5]
      name: where the middle walkway meets the east aisle
    p030_145:
      xy: [3, 14.5]
      name: the west aisle by the design desks
    p210_145:
      xy: [21, 14.5]
      name: aisle 3 by the product desks
    p330_145:
      xy: [33, 14.5]
      name: the east aisle by the product desks
    p015_178:
      xy: [1.5, 17.8]
      name: the north walkway by the design desks
    p030_178:
      xy: [3, 17.8]
      name: where the north walkway meets the west aisle
    p080_178:
      xy: [8, 17.8]
      name: where the north walkway meets the second door of the quiet room
    p110_178:
      xy: [11, 17.8]
      name: where the north walkway meets aisle 2
    p190_178:
      xy: [19, 17.8]
      name: where the north walkway meets the meeting room door
    p210_178:
      xy: [21, 17.8]
      name: where the north walkway meets aisle 3
    p290_178:
      xy: [29, 17.8]
      name: where the north walkway meets the kitchenette door
    p330_178:
      xy: [33, 17.8]
      name: where the north walkway meets the east aisle
    p340_178:
      xy: [34, 17.8]
      name: the north walkway by the filing cabinets
    p015_225:
      xy: [1.5, 22.5]
      name: the quiet room by the open-plan floor
    p030_225:
      xy: [3, 22.5]
      name: where the first door of the quiet room meets the quiet room
    quiet_room:
      xy: [5.5, 22.5]
      name: the quiet room
    p080_225:
      xy: [8, 22.5]
      name: where the second door of the quiet room meets the quiet room
    p115_225:
      xy: [11.5, 22.5]
      name: the quiet room by the quiet room sofa
    meeting_room:
      xy: [19, 22.5]
      name: the meeting room
    p265_225:
      xy: [26.5, 22.5]
      name: the kitchenette by the kitchen counter
    p290_225:
      xy: [29, 22.5]
      name: where the kitchenette door meets the kitchenette
    kitchenette:
      xy: [31, 22.5]
      name: the kitchenette
    p335_225:
      xy: [33.5, 22.5]
      name: the kitchenette by the fridge
  edges:
  - [entrance, p135_013]
  - [entrance, p160_048]
  - [entrance, reception]
  - [kitchenette, p290_225]
  - [kitchenette, p335_225]
  - [meeting_room, p190_178]
  - [p015_048, p030_048]
  - [p015_178, p030_178]
  - [p015_225, p030_225]
  - [p030_013, p070_013]
  - [p030_048, p030_075]
  - [p030_048, p070_048]
  - [p030_075, p030_105]
  - [p030_105, p030_145]
  - [p030_105, p070_105]
  - [p030_145, p030_178]
  - [p030_178, p030_225]
  - [p030_178, p080_178]
  - [p030_225, quiet_room]
  - [p070_013, p070_048]
  - [p070_013, p135_013]
  - [p070_048, p110_048]
  - [p070_105, p110_105]
  - [p080_178, p080_225]
  - [p080_178, p110_178]
  - [p080_225, p115_225]
  - [p080_225, quiet_room]
  - [p110_048, p110_075]
  - [p110_048, p160_048]
  - [p110_075, p110_105]
  - [p110_105, p110_178]
  - [p110_105, printer]
  - [p110_178, p190_178]
  - [p160_048, p210_048]
  - [p190_178, p210_178]
  - [p210_048, p210_075]
  - [p210_048, p270_048]
  - [p210_075, p210_105]
  - [p210_105, p210_145]
  - [p210_105, p270_105]
  - [p210_105, printer]
  - [p210_145, p210_178]
  - [p210_178, p290_178]
  - [p265_225, p290_225]
  - [p270_013, p270_048]
  - [p270_013, p330_013]
  - [p270_013, reception]
  - [p270_048, p330_048]
  - [p270_105, p330_105]
  - [p290_178, p290_225]
  - [p290_178, p330_178]
  - [p330_048, p330_075]
  - [p330_048, p340_048]
  - [p330_075, p330_105]
  - [p330_105, p330_145]
  - [p330_145, p330_178]
  - [p330_178, p340_178]
