# An airport gate area: travellers leave the security checkpoint into the exit hall, and
# three passages through its wall lead to the gate floor, where banks of seats for gates
# B10 and B12 stand between four north-south aisles and three walkways (the north one is
# the concourse). Along the concourse: the glass-walled lounge of gate B14 (two
# entrances), the café and the restrooms. Windows look out on the apron; a staff-only door
# leads off the west aisle. The `map` at the end is generated from `aisles`
# (python -m cors.benchmark.regen FILE).
id: airport-v2
name: Airport gate area
size: [36, 26]
floor: {color: "#c9c6bd", tile: 0.6}     # pale terrazzo tiles
walls:
  - {from: [0, 0], to: [15, 0], height: 3.0, thickness: 0.2}
  - {from: [17, 0], to: [36, 0], height: 3.0, thickness: 0.2}
  - {from: [36, 0], to: [36, 26], height: 3.0, thickness: 0.2}
  - {from: [36, 26], to: [0, 26], height: 3.0, thickness: 0.2}
  - {from: [0, 26], to: [0, 10.0], height: 3.0, thickness: 0.2}
  - {from: [0, 8.8], to: [0, 0], height: 3.0, thickness: 0.2}
  # the exit hall's wall, with passages to the gate floor at x = 7, 16 and 27
  - {from: [0, 3.6], to: [6, 3.6], height: 3.0, thickness: 0.2}
  - {from: [8, 3.6], to: [15, 3.6], height: 3.0, thickness: 0.2}
  - {from: [17, 3.6], to: [26, 3.6], height: 3.0, thickness: 0.2}
  - {from: [28, 3.6], to: [36, 3.6], height: 3.0, thickness: 0.2}
  # the concourse wall: the lounge's entrances at x = 3 and 8, the café at 19, the restrooms at 29
  - {from: [0, 19.4], to: [2, 19.4], height: 3.0, thickness: 0.2}
  - {from: [4, 19.4], to: [7, 19.4], height: 3.0, thickness: 0.2}
  - {from: [9, 19.4], to: [18, 19.4], height: 3.0, thickness: 0.2}
  - {from: [20, 19.4], to: [28, 19.4], height: 3.0, thickness: 0.2}
  - {from: [30, 19.4], to: [36, 19.4], height: 3.0, thickness: 0.2}
  - {from: [13, 19.4], to: [13, 26], height: 3.0, thickness: 0.2}
  - {from: [25, 19.4], to: [25, 26], height: 3.0, thickness: 0.2}
zones:
  - {id: exit_hall, name: "the security exit hall", rect: [0, 0, 36, 3.6], floor: "#b7b4ac"}
  - {id: gate_floor, name: "the gate floor", rect: [0, 3.6, 36, 19.4], floor: "#c9c6bd"}
  - {id: lounge, name: "the gate B14 lounge", rect: [0, 19.4, 13, 26], floor: "#8f9aa6"}
  - {id: cafe, name: "the café", rect: [13, 19.4, 25, 26], floor: "#a8876a"}
  - {id: restrooms, name: "the restrooms", rect: [25, 19.4, 36, 26], floor: "#dfe3e6"}
furniture:
  # banks of seats between the aisles and walkways, two back-to-back rows each
  - {id: seats_sw, kind: seats, rect: [4.4, 6.2, 9.6, 7.4], height: 0.85, label: "the west seats"}
  - {id: seats_sw2, kind: seats, rect: [4.4, 7.9, 9.6, 9.1], height: 0.85}
  - {id: seats_nw, kind: seats, rect: [4.4, 11.9, 9.6, 13.1], height: 0.85, label: "the window seats"}
  - {id: seats_nw2, kind: seats, rect: [4.4, 15.2, 9.6, 16.4], height: 0.85}
  - {id: seats_s, kind: seats, rect: [12.4, 6.2, 16.4, 7.4], height: 0.85, label: "the gate B12 seats"}
  - {id: seats_s2, kind: seats, rect: [12.4, 7.9, 16.4, 9.1], height: 0.85}
  - {id: podium_b12, kind: gate_podium, rect: [17.6, 8.6, 18.8, 9.3], height: 1.05, label: "gate B12", facing: north}
  - {id: seats_n, kind: seats, rect: [12.4, 11.9, 19.6, 13.1], height: 0.85, label: "the middle seats"}
  - {id: vending, kind: vending_machine, rect: [13.0, 15.4, 14.0, 16.2], height: 1.85, label: "the vending machine", facing: north}
  - {id: plant_n, kind: plant, rect: [18.4, 15.4, 19.4, 16.4], height: 1.4}
  - {id: seats_se, kind: seats, rect: [22.4, 6.2, 31.6, 7.4], height: 0.85, label: "the gate B10 seats"}
  - {id: seats_se2, kind: seats, rect: [22.4, 7.9, 31.6, 9.1], height: 0.85}
  - {id: seats_ne, kind: seats, rect: [22.4, 11.9, 31.6, 13.1], height: 0.85, label: "the east seats"}
  - {id: seats_ne2, kind: seats, rect: [22.4, 15.2, 31.6, 16.4], height: 0.85}
  - {id: podium_b10, kind: gate_podium, rect: [34.4, 9.8, 35.1, 11.0], height: 1.05, label: "gate B10", facing: west}
  - {id: charging, kind: cabinet, rect: [34.9, 16.4, 35.6, 17.0], height: 1.1, label: "the charging station"}
  - {id: windows_e, kind: window, rect: [35.9, 5.0, 36.1, 17.0], height: 2.5}
  - {id: windows_w, kind: window, rect: [-0.1, 12.6, 0.1, 18.6], height: 2.5}
  - {id: staff_door, kind: door, rect: [-0.1, 8.8, 0.1, 10.0], state: staff_only}
  # the exit hall
  - {id: info_desk, kind: gate_desk, rect: [20.0, 0.3, 23.0, 0.7], height: 1.05, label: "the information desk"}
  - {id: hall_seats, kind: seats, rect: [2.0, 0.2, 4.4, 0.7], height: 0.85, label: "the exit hall seats", facing: north}
  - {id: hall_plant, kind: plant, rect: [33.6, 0.4, 34.6, 1.4], height: 1.4, label: "the exit hall palm"}
  - {id: hall_vending, kind: vending_machine, rect: [12.8, 0.15, 13.8, 0.9], height: 1.85, label: "the drinks machine", facing: north}
  - {id: security_exit, kind: door, rect: [15, -0.1, 17, 0.1], state: open}
  # the lounge, the café and the restrooms
  - {id: lounge_seats, kind: seats, rect: [9.0, 24.4, 12.4, 25.6], height: 0.85, label: "the lounge seats"}
  - {id: podium_b14, kind: gate_podium, rect: [9.4, 20.6, 10.1, 21.8], height: 1.05, label: "gate B14", facing: west}
  - {id: lounge_windows, kind: window, rect: [0.5, 25.9, 12.5, 26.1], height: 2.5}
  - {id: lounge_glass, kind: window, rect: [9.2, 19.3, 12.8, 19.5], height: 2.8}
  - {id: cafe_counter, kind: counter, rect: [15.6, 24.8, 22.4, 25.6], height: 1.0, label: "the café counter"}
  - {id: cafe_table_1, kind: table, rect: [14.0, 20.6, 15.0, 21.6], height: 0.75}
  - {id: cafe_table_2, kind: table, rect: [22.8, 20.6, 23.8, 21.6], height: 0.75}
  - {id: cafe_windows, kind: window, rect: [13.5, 25.9, 15.2, 26.1], height: 2.5}
  - {id: washbasins, kind: counter, rect: [26.0, 24.8, 35.6, 25.6], height: 0.9, label: "the washbasins"}
  - {id: hand_dryers, kind: cabinet, rect: [34.9, 20.0, 35.6, 20.8], height: 1.4, label: "the hand dryers"}
  - {id: restroom_door, kind: door, rect: [28, 19.3, 30, 19.5], state: open}
signs:
  - {text: "GATE B14", at: [5.5, 19.6], height: 2.4, width: 1.6}
  - {text: "CAFE", at: [19, 19.6], height: 2.4, width: 1.2}
  - {text: "TOILETS", at: [29, 19.6], height: 2.4, width: 1.4}
  - {text: "INFORMATION", at: [21.5, 0.2], height: 2.2, width: 1.8}
landmarks:
  - {id: security_exit, name: "the security exit", at: [16, 1.3]}
  - {id: info_desk, name: "the information desk", at: [21.5, 1.3]}
  - {id: gate_b12, name: "gate B12", at: [18, 10.5]}
  - {id: gate_b14, name: "the gate B14 lounge", at: [5.5, 22.5]}
  - {id: cafe, name: "the café", at: [19, 22.5]}
  - {id: restrooms, name: "the restrooms", at: [31, 22.5]}
aisles:
  - {name: "the south walkway", from: [1.5, 4.8], to: [34, 4.8]}
  - {name: "the middle walkway", from: [3, 10.5], to: [33, 10.5], stops: [7, 18, 27]}
  - {name: "the concourse", from: [1.5, 17.8], to: [34, 17.8]}
  - {name: "the west aisle", from: [3, 4.8], to: [3, 17.8], stops: [7.5, 14.5]}
  - {name: "aisle 2", from: [11, 4.8], to: [11, 17.8], stops: [7.5]}
  - {name: "aisle 3", from: [21, 4.8], to: [21, 17.8], stops: [7.5, 14.5]}
  - {name: "the east aisle", from: [33, 4.8], to: [33, 17.8], stops: [7.5, 14.5]}
  - {name: "the exit hall", from: [3, 1.3], to: [33, 1.3], stops: [13.5, 21.5]}
  - {name: "the west passage", from: [7, 1.3], to: [7, 4.8]}
  - {name: "the middle passage", from: [16, 1.3], to: [16, 4.8]}
  - {name: "the east passage", from: [27, 1.3], to: [27, 4.8]}
  - {name: "the lounge's first entrance", from: [3, 17.8], to: [3, 22.5]}
  - {name: "the lounge's second entrance", from: [8, 17.8], to: [8, 22.5]}
  - {name: "the café entrance", from: [19, 17.8], to: [19, 22.5]}
  - {name: "the restroom door", from: [29, 17.8], to: [29, 22.5]}
  - {name: "the lounge", from: [1.5, 22.5], to: [11.5, 22.5], stops: [5.5]}
  - {name: "the restrooms", from: [26.5, 22.5], to: [33.5, 22.5], stops: [31]}
map:
  places:
    p030_013:
      xy: [3, 1.3]
      name: the exit hall by the exit hall seats
    p070_013:
      xy: [7, 1.3]
      name: where the exit hall meets the west passage
    p135_013:
      xy: [13.5, 1.3]
      name: the exit hall by the drinks machine
    security_exit:
      xy: [16, 1.3]
      name: the security exit
    info_desk:
      xy: [21.5, 1.3]
      name: the information desk
    p270_013:
      xy: [27, 1.3]
      name: where the exit hall meets the east passage
    p330_013:
      xy: [33, 1.3]
      name: the exit hall by the exit hall palm
    p015_048:
      xy: [1.5, 4.8]
      name: the south walkway by the west seats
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
      name: the south walkway by the gate B10 seats
    p030_075:
      xy: [3, 7.5]
      name: the west aisle by the west seats
    p110_075:
      xy: [11, 7.5]
      name: aisle 2 by the gate B12 seats
    p210_075:
      xy: [21, 7.5]
      name: aisle 3 by the gate B10 seats
    p330_075:
      xy: [33, 7.5]
      name: the east aisle by the gate B10 seats
    p030_105:
      xy: [3, 10.5]
      name: where the middle walkway meets the west aisle
    p070_105:
      xy: [7, 10.5]
      name: the middle walkway by the window seats
    p110_105:
      xy: [11, 10.5]
      name: where the middle walkway meets aisle 2
    gate_b12:
      xy: [18, 10.5]
      name: gate B12
    p210_105:
      xy: [21, 10.5]
      name: where the middle walkway meets aisle 3
    p270_105:
      xy: [27, 10.5]
      name: the middle walkway by the east seats
    p330_105:
      xy: [33, 10.5]
      name: where the middle walkway meets the east aisle
    p030_145:
      xy: [3, 14.5]
      name: the west aisle by the window seats
    p210_145:
      xy: [21, 14.5]
      name: aisle 3 by the east seats
    p330_145:
      xy: [33, 14.5]
      name: the east aisle by the east seats
    p015_178:
      xy: [1.5, 17.8]
      name: the concourse by the gate B14 lounge
    p030_178:
      xy: [3, 17.8]
      name: where the concourse meets the west aisle
    p080_178:
      xy: [8, 17.8]
      name: where the concourse meets the lounge's second entrance
    p110_178:
      xy: [11, 17.8]
      name: where the concourse meets aisle 2
    p190_178:
      xy: [19, 17.8]
      name: "where the concourse meets the caf\xE9 entrance"
    p210_178:
      xy: [21, 17.8]
      name: where the concourse meets aisle 3
    p290_178:
      xy: [29, 17.8]
      name: where the concourse meets the restroom door
    p330_178:
      xy: [33, 17.8]
      name: where the concourse meets the east aisle
    p340_178:
      xy: [34, 17.8]
      name: the concourse by the charging station
    p015_225:
      xy: [1.5, 22.5]
      name: the lounge by the gate floor
    p030_225:
      xy: [3, 22.5]
      name: where the lounge's first entrance meets the lounge
    gate_b14:
      xy: [5.5, 22.5]
      name: the gate B14 lounge
    p080_225:
      xy: [8, 22.5]
      name: where the lounge's second entrance meets the lounge
    p115_225:
      xy: [11.5, 22.5]
      name: the lounge by gate B14
    cafe:
      xy: [19, 22.5]
      name: "the caf\xE9"
    p265_225:
      xy: [26.5, 22.5]
      name: the restrooms by the washbasins
    p290_225:
      xy: [29, 22.5]
      name: where the restroom door meets the restrooms
    restrooms:
      xy: [31, 22.5]
      name: the restrooms
    p335_225:
      xy: [33.5, 22.5]
      name: the restrooms by the hand dryers
  edges:
  - [cafe, p190_178]
  - [gate_b12, p110_105]
  - [gate_b12, p210_105]
  - [gate_b14, p030_225]
  - [gate_b14, p080_225]
  - [info_desk, p270_013]
  - [info_desk, security_exit]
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
  - [p070_013, p070_048]
  - [p070_013, p135_013]
  - [p070_048, p110_048]
  - [p070_105, p110_105]
  - [p080_178, p080_225]
  - [p080_178, p110_178]
  - [p080_225, p115_225]
  - [p110_048, p110_075]
  - [p110_048, p160_048]
  - [p110_075, p110_105]
  - [p110_105, p110_178]
  - [p110_178, p190_178]
  - [p135_013, security_exit]
  - [p160_048, p210_048]
  - [p160_048, security_exit]
  - [p190_178, p210_178]
  - [p210_048, p210_075]
  - [p210_048, p270_048]
  - [p210_075, p210_105]
  - [p210_105, p210_145]
  - [p210_105, p270_105]
  - [p210_145, p210_178]
  - [p210_178, p290_178]
  - [p265_225, p290_225]
  - [p270_013, p270_048]
  - [p270_013, p330_013]
  - [p270_048, p330_048]
  - [p270_105, p330_105]
  - [p290_178, p290_225]
  - [p290_178, p330_178]
  - [p290_225, restrooms]
  - [p330_048, p330_075]
  - [p330_048, p340_048]
  - [p330_075, p330_105]
  - [p330_105, p330_145]
  - [p330_145, p330_178]
  - [p330_178, p340_178]
  - [p335_225, restrooms]
