# An airport's gate pier: travellers leave the security checkpoint through its exit (an
# open door in the south wall) into the exit hall, and three passages (2-2.6 m wide,
# 5.5 m long, either side of the duty-free shop and the staff room) lead north onto the
# concourse, a 5 m wide walkway the length of the pier, walked in two lanes. Gates line
# both sides: to the north gates B11 and B13, each two banks of back-to-back seat rows
# with aisles between them, a podium by its jet-bridge door and windows on the apron; to
# the south-west the glass-walled lounge (hold room) of gate B10 with two entrances, and
# to the south-east the open seating of gate B12. The café and the restrooms open off the
# concourse's north-east end; a staff-only door leads to the apron stairs at the end of
# gate B11's middle aisle. The `map` at the end is generated from `aisles`
# (cors bench regen airport --data examples/airport-env).
id: airport-v2
name: Airport gate pier
size: [46, 27]
floor: {color: "#c9c6bd", tile: 0.6}     # pale terrazzo tiles
walls:
  # the outer walls: the security exit at x = 22-24 in the south wall, the staff-only
  # door at x = 8.4-9.6 in the north wall
  - {from: [0, 0], to: [22, 0], height: 3.0, thickness: 0.2}
  - {from: [24, 0], to: [46, 0], height: 3.0, thickness: 0.2}
  - {from: [46, 0], to: [46, 27], height: 3.0, thickness: 0.2}
  - {from: [46, 27], to: [9.6, 27], height: 3.0, thickness: 0.2}
  - {from: [8.4, 27], to: [0, 27], height: 3.0, thickness: 0.2}
  - {from: [0, 27], to: [0, 0], height: 3.0, thickness: 0.2}
  # gate B10's lounge: glass towards the concourse, entrances at x = 1-4 and 7.5-10.5
  - {from: [0, 10], to: [1, 10], height: 3.0, thickness: 0.2}
  - {from: [4, 10], to: [7.5, 10], height: 3.0, thickness: 0.2}
  - {from: [10.5, 10], to: [12, 10], height: 3.0, thickness: 0.2}
  - {from: [12, 0], to: [12, 10], height: 3.0, thickness: 0.2}
  # the exit hall's north wall, with the three passages at x = 15-17, 22-24 and 31.4-34
  - {from: [12, 4.5], to: [15, 4.5], height: 3.0, thickness: 0.2}
  - {from: [17, 4.5], to: [22, 4.5], height: 3.0, thickness: 0.2}
  - {from: [24, 4.5], to: [31.4, 4.5], height: 3.0, thickness: 0.2}
  - {from: [34, 0], to: [34, 10], height: 3.0, thickness: 0.2}
  # the passages' sides: the duty-free shop (x 17-22) and the staff room (x 24-31.4)
  - {from: [15, 4.5], to: [15, 10], height: 3.0, thickness: 0.2}
  - {from: [17, 4.5], to: [17, 10], height: 3.0, thickness: 0.2}
  - {from: [22, 4.5], to: [22, 10], height: 3.0, thickness: 0.2}
  - {from: [24, 4.5], to: [24, 10], height: 3.0, thickness: 0.2}
  - {from: [31.4, 4.5], to: [31.4, 10], height: 3.0, thickness: 0.2}
  - {from: [12, 10], to: [15, 10], height: 3.0, thickness: 0.2}
  - {from: [17, 10], to: [22, 10], height: 3.0, thickness: 0.2}
  - {from: [24, 10], to: [31.4, 10], height: 3.0, thickness: 0.2}
  # the café (x 32-39) and the restrooms (x 39-46), doors at x = 34.5-36.5 and 41.5-43.5
  - {from: [32, 15], to: [34.5, 15], height: 3.0, thickness: 0.2}
  - {from: [36.5, 15], to: [41.5, 15], height: 3.0, thickness: 0.2}
  - {from: [43.5, 15], to: [46, 15], height: 3.0, thickness: 0.2}
  - {from: [32, 15], to: [32, 27], height: 3.0, thickness: 0.2}
  - {from: [39, 15], to: [39, 27], height: 3.0, thickness: 0.2}
zones:
  - {id: exit_hall, name: "the security exit hall", rect: [12, 0, 34, 4.5], floor: "#b7b4ac"}
  - {id: concourse, name: "the concourse", rect: [0, 10, 46, 15], floor: "#d3d0c6"}
  - {id: gate_b11, name: "gate B11", rect: [0, 15, 16, 27], floor: "#c9c6bd"}
  - {id: gate_b13, name: "gate B13", rect: [16, 15, 32, 27], floor: "#c9c6bd"}
  - {id: lounge, name: "the gate B10 lounge", rect: [0, 0, 12, 10], floor: "#8f9aa6"}
  - {id: gate_b12, name: "gate B12", rect: [34, 0, 46, 10], floor: "#c9c6bd"}
  - {id: duty_free, name: "the duty-free shop", rect: [17, 4.5, 22, 10], floor: "#9c8f7a"}
  - {id: staff_room, name: "the staff room", rect: [24, 4.5, 31.4, 10], floor: "#b0b0a8"}
  - {id: cafe, name: "the café", rect: [32, 15, 39, 27], floor: "#a8876a"}
  - {id: restrooms, name: "the restrooms", rect: [39, 15, 46, 27], floor: "#dfe3e6"}
furniture:
  # gate B11: two banks of back-to-back seat rows each side of its middle aisle
  - {id: b11_w1, kind: seats, rect: [3.7, 15.6, 7.8, 16.6], height: 0.85, facing: south, label: "the gate B11 seats"}
  - {id: b11_w2, kind: seats, rect: [3.7, 17.4, 7.8, 18.4], height: 0.85, facing: north}
  - {id: b11_w3, kind: seats, rect: [3.7, 20.6, 7.8, 21.6], height: 0.85, facing: south}
  - {id: b11_w4, kind: seats, rect: [3.7, 22.4, 7.8, 23.4], height: 0.85, facing: north, label: "the gate B11 window seats"}
  - {id: b11_e1, kind: seats, rect: [10.2, 15.6, 14.8, 16.6], height: 0.85, facing: south}
  - {id: b11_e2, kind: seats, rect: [10.2, 17.4, 14.8, 18.4], height: 0.85, facing: north}
  - {id: b11_e3, kind: seats, rect: [10.2, 20.6, 14.8, 21.6], height: 0.85, facing: south}
  - {id: b11_e4, kind: seats, rect: [10.2, 22.4, 14.8, 23.4], height: 0.85, facing: north}
  - {id: podium_b11, kind: gate_podium, rect: [12.3, 25.9, 13.5, 26.6], height: 1.05, label: "gate B11's podium", facing: south}
  - {id: bridge_b11, kind: door, rect: [13.9, 26.9, 15.3, 27.1], state: closed}
  - {id: staff_door, kind: door, rect: [8.4, 26.9, 9.6, 27.1], state: staff_only, label: "the staff-only door"}
  - {id: windows_b11, kind: window, rect: [0.4, 26.9, 8.0, 27.1], height: 2.5}
  # gate B13, the same
  - {id: b13_w1, kind: seats, rect: [17.2, 15.6, 21.8, 16.6], height: 0.85, facing: south, label: "the gate B13 seats"}
  - {id: b13_w2, kind: seats, rect: [17.2, 17.4, 21.8, 18.4], height: 0.85, facing: north}
  - {id: b13_w3, kind: seats, rect: [17.2, 20.6, 21.8, 21.6], height: 0.85, facing: south}
  - {id: b13_w4, kind: seats, rect: [17.2, 22.4, 21.8, 23.4], height: 0.85, facing: north}
  - {id: b13_e1, kind: seats, rect: [24.2, 15.6, 28.8, 16.6], height: 0.85, facing: south}
  - {id: b13_e2, kind: seats, rect: [24.2, 17.4, 28.8, 18.4], height: 0.85, facing: north}
  - {id: b13_e3, kind: seats, rect: [24.2, 20.6, 28.8, 21.6], height: 0.85, facing: south}
  - {id: b13_e4, kind: seats, rect: [24.2, 22.4, 28.8, 23.4], height: 0.85, facing: north, label: "the gate B13 window seats"}
  - {id: podium_b13, kind: gate_podium, rect: [26.3, 25.9, 27.5, 26.6], height: 1.05, label: "gate B13's podium", facing: south}
  - {id: bridge_b13, kind: door, rect: [27.9, 26.9, 29.3, 27.1], state: closed}
  - {id: windows_b13, kind: window, rect: [16.5, 26.9, 25.8, 27.1], height: 2.5}
  - {id: charging, kind: cabinet, rect: [30.9, 16.0, 31.6, 16.7], height: 1.1, label: "the charging station"}
  # gate B10's lounge
  - {id: b10_seats_1, kind: seats, rect: [1.2, 2.6, 10.8, 3.6], height: 0.85, facing: north, label: "the gate B10 seats"}
  - {id: b10_seats_2, kind: seats, rect: [4.4, 7.4, 7.1, 8.4], height: 0.85, facing: south, label: "the lounge's middle seats"}
  - {id: podium_b10, kind: gate_podium, rect: [10.8, 5.4, 11.5, 6.6], height: 1.05, label: "gate B10's podium", facing: west}
  - {id: windows_b10, kind: window, rect: [0.5, -0.1, 11.5, 0.1], height: 2.5}
  - {id: glass_b10, kind: window, rect: [4.1, 9.9, 7.4, 10.1], height: 2.8}
  # the exit hall
  - {id: security_exit, kind: door, rect: [22, -0.1, 24, 0.1], state: open}
  - {id: info_desk, kind: gate_desk, rect: [18.5, 0.3, 21.0, 0.7], height: 1.05, label: "the information desk"}
  - {id: hall_vending, kind: vending_machine, rect: [26.0, 0.15, 27.0, 0.9], height: 1.85, label: "the drinks machine", facing: north}
  - {id: hall_seats, kind: seats, rect: [12.5, 0.2, 14.9, 0.7], height: 0.85, label: "the exit hall seats", facing: north}
  - {id: hall_plant, kind: plant, rect: [33.0, 0.3, 33.8, 1.1], height: 1.4, label: "the exit hall palm"}
  # the duty-free shop and the staff room, behind the passages' walls
  - {id: duty_free_shelves, kind: shelf, rect: [17.4, 5.0, 21.6, 5.6], height: 1.8}
  - {id: staff_lockers, kind: cabinet, rect: [24.4, 5.0, 28.6, 5.6], height: 1.9}
  # gate B12's open seating
  - {id: b12_seats_1, kind: seats, rect: [37.0, 3.6, 43.0, 4.6], height: 0.85, facing: south, label: "the gate B12 seats"}
  - {id: b12_seats_2, kind: seats, rect: [37.0, 5.4, 43.0, 6.4], height: 0.85, facing: north}
  - {id: b12_seats_3, kind: seats, rect: [37.0, 7.8, 43.0, 8.8], height: 0.85, facing: north, label: "the gate B12 front seats"}
  - {id: podium_b12, kind: gate_podium, rect: [39.4, 0.4, 40.6, 1.1], height: 1.05, label: "gate B12's podium", facing: north}
  - {id: windows_b12, kind: window, rect: [34.5, -0.1, 38.8, 0.1], height: 2.5}
  - {id: vending, kind: vending_machine, rect: [45.1, 10.6, 45.9, 11.6], height: 1.85, label: "the vending machine", facing: west}
  # the café and the restrooms
  - {id: cafe_counter, kind: counter, rect: [32.4, 24.8, 38.6, 25.6], height: 1.0, label: "the café counter"}
  - {id: cafe_table_1, kind: table, rect: [32.6, 17.0, 33.6, 18.0], height: 0.75}
  - {id: cafe_table_2, kind: table, rect: [37.4, 17.0, 38.4, 18.0], height: 0.75}
  - {id: cafe_table_3, kind: table, rect: [32.6, 21.6, 33.6, 22.6], height: 0.75}
  - {id: washbasins, kind: counter, rect: [39.4, 24.8, 45.6, 25.6], height: 0.9, label: "the washbasins"}
  - {id: changing_table, kind: cabinet, rect: [39.2, 19.9, 39.9, 21.1], height: 0.9, label: "the baby-changing table"}
  - {id: hand_dryers, kind: cabinet, rect: [45.0, 17.0, 45.7, 17.8], height: 1.4, label: "the hand dryers"}
  - {id: restroom_door, kind: door, rect: [41.5, 14.9, 43.5, 15.1], state: open}
  - {id: plant_w, kind: plant, rect: [0.3, 10.4, 1.1, 11.2], height: 1.4, label: "the concourse palm"}
signs:
  - {text: "GATE B10", at: [5.75, 10.2], height: 2.4, width: 1.4}
  - {text: "GATE B11", at: [6, 14.8], height: 2.6, width: 1.4}
  - {text: "GATE B13", at: [20, 14.8], height: 2.6, width: 1.4}
  - {text: "GATE B12", at: [40, 10.2], height: 2.6, width: 1.4}
  - {text: "CAFE", at: [35.5, 15.2], height: 2.4, width: 1.2}
  - {text: "TOILETS", at: [42.5, 15.2], height: 2.4, width: 1.4}
  - {text: "INFORMATION", at: [19.7, 0.2], height: 2.2, width: 1.8}
  - {text: "DUTY FREE", at: [19.5, 4.3], height: 2.6, width: 1.8}
landmarks:
  - {id: security_exit, name: "the security exit", at: [23, 2]}
  - {id: info_desk, name: "the information desk", at: [19.5, 2]}
  - {id: duty_free, name: "the duty-free shop", at: [17.5, 2]}
  - {id: gate_b10, name: "gate B10", at: [7, 6]}
  - {id: gate_b11, name: "gate B11", at: [12.5, 25]}
  - {id: gate_b13, name: "gate B13", at: [26.5, 25]}
  - {id: gate_b12, name: "gate B12", at: [40, 2]}
  - {id: cafe, name: "the café", at: [35.5, 20.5]}
  - {id: restrooms, name: "the restrooms", at: [42.5, 20.5]}
aisles:
  - {name: "the concourse's south side", from: [2.5, 11.5], to: [44.5, 11.5]}
  - {name: "the concourse's north side", from: [2.5, 13.5], to: [44.5, 13.5]}
  - {name: "gate B11's west aisle", from: [2.5, 11.5], to: [2.5, 25]}
  - {name: "gate B11's middle aisle", from: [9, 11.5], to: [9, 25]}
  - {name: "the aisle between gates B11 and B13", from: [16, 11.5], to: [16, 25]}
  - {name: "gate B13's middle aisle", from: [23, 11.5], to: [23, 25]}
  - {name: "gate B13's east aisle", from: [30, 13.5], to: [30, 25]}
  - {name: "the aisle between the seat rows", from: [2.5, 19.5], to: [30, 19.5]}
  - {name: "the window walkway", from: [2.5, 25], to: [30, 25], stops: [12.5, 26.5]}
  - {name: "the lounge's west entrance", from: [2.5, 11.5], to: [2.5, 6]}
  - {name: "the lounge's east entrance", from: [9, 11.5], to: [9, 6]}
  - {name: "the gate B10 lounge", from: [1.5, 6], to: [10.3, 6], stops: [5, 7]}
  - {name: "the exit hall", from: [13.5, 2], to: [32.5, 2], stops: [17.5, 19.5, 26.5]}
  - {name: "the west passage", from: [16, 2], to: [16, 11.5]}
  - {name: "the middle passage", from: [23, 2], to: [23, 11.5]}
  - {name: "the east passage", from: [32.5, 2], to: [32.5, 11.5]}
  - {name: "gate B12's west aisle", from: [35.5, 11.5], to: [35.5, 2]}
  - {name: "gate B12's east aisle", from: [44.5, 11.5], to: [44.5, 2]}
  - {name: "gate B12's window walkway", from: [35.5, 2], to: [44.5, 2], stops: [40]}
  - {name: "the café entrance", from: [35.5, 13.5], to: [35.5, 20.5]}
  - {name: "the restroom door", from: [42.5, 13.5], to: [42.5, 20.5]}
  - {name: "the restrooms", from: [40.5, 20.5], to: [44.5, 20.5]}
map:
  places:
    p135_020:
      xy: [13.5, 2]
      name: the exit hall by the exit hall seats
    p160_020:
      xy: [16, 2]
      name: where the exit hall meets the west passage
    duty_free:
      xy: [17.5, 2]
      name: the duty-free shop
    info_desk:
      xy: [19.5, 2]
      name: the information desk
    security_exit:
      xy: [23, 2]
      name: the security exit
    p265_020:
      xy: [26.5, 2]
      name: the exit hall by the drinks machine
    p325_020:
      xy: [32.5, 2]
      name: where the exit hall meets the east passage
    p355_020:
      xy: [35.5, 2]
      name: where gate B12's west aisle meets gate B12's window walkway
    gate_b12:
      xy: [40, 2]
      name: gate B12
    p445_020:
      xy: [44.5, 2]
      name: where gate B12's east aisle meets gate B12's window walkway
    p015_060:
      xy: [1.5, 6]
      name: the gate B10 lounge by the gate B10 seats
    p025_060:
      xy: [2.5, 6]
      name: where the lounge's west entrance meets the gate B10 lounge
    p050_060:
      xy: [5, 6]
      name: the gate B10 lounge by the lounge's middle seats
    gate_b10:
      xy: [7, 6]
      name: gate B10
    p090_060:
      xy: [9, 6]
      name: where the lounge's east entrance meets the gate B10 lounge
    p103_060:
      xy: [10.3, 6]
      name: the gate B10 lounge by gate B10's podium
    p025_115:
      xy: [2.5, 11.5]
      name: where the concourse's south side meets gate B11's west aisle
    p090_115:
      xy: [9, 11.5]
      name: where the concourse's south side meets gate B11's middle aisle
    p160_115:
      xy: [16, 11.5]
      name: where the concourse's south side meets the aisle between gates B11 and B13
    p230_115:
      xy: [23, 11.5]
      name: where the concourse's south side meets gate B13's middle aisle
    p325_115:
      xy: [32.5, 11.5]
      name: where the concourse's south side meets the east passage
    p355_115:
      xy: [35.5, 11.5]
      name: where the concourse's south side meets gate B12's west aisle
    p445_115:
      xy: [44.5, 11.5]
      name: where the concourse's south side meets gate B12's east aisle
    p025_135:
      xy: [2.5, 13.5]
      name: where the concourse's north side meets gate B11's west aisle
    p090_135:
      xy: [9, 13.5]
      name: where the concourse's north side meets gate B11's middle aisle
    p160_135:
      xy: [16, 13.5]
      name: where the concourse's north side meets the aisle between gates B11 and B13
    p230_135:
      xy: [23, 13.5]
      name: where the concourse's north side meets gate B13's middle aisle
    p300_135:
      xy: [30, 13.5]
      name: where the concourse's north side meets gate B13's east aisle
    p355_135:
      xy: [35.5, 13.5]
      name: "where the concourse's north side meets the caf\xE9 entrance"
    p425_135:
      xy: [42.5, 13.5]
      name: where the concourse's north side meets the restroom door
    p445_135:
      xy: [44.5, 13.5]
      name: the concourse's north side by the vending machine
    p025_195:
      xy: [2.5, 19.5]
      name: where gate B11's west aisle meets the aisle between the seat rows
    p090_195:
      xy: [9, 19.5]
      name: where gate B11's middle aisle meets the aisle between the seat rows
    p160_195:
      xy: [16, 19.5]
      name: where the aisle between gates B11 and B13 meets the aisle between the seat rows
    p230_195:
      xy: [23, 19.5]
      name: where gate B13's middle aisle meets the aisle between the seat rows
    p300_195:
      xy: [30, 19.5]
      name: where gate B13's east aisle meets the aisle between the seat rows
    cafe:
      xy: [35.5, 20.5]
      name: "the caf\xE9"
    p405_205:
      xy: [40.5, 20.5]
      name: the restrooms by the baby-changing table
    restrooms:
      xy: [42.5, 20.5]
      name: the restrooms
    p445_205:
      xy: [44.5, 20.5]
      name: the restrooms by the hand dryers
    p025_250:
      xy: [2.5, 25]
      name: where gate B11's west aisle meets the window walkway
    p090_250:
      xy: [9, 25]
      name: where gate B11's middle aisle meets the window walkway
    gate_b11:
      xy: [12.5, 25]
      name: gate B11
    p160_250:
      xy: [16, 25]
      name: where the aisle between gates B11 and B13 meets the window walkway
    p230_250:
      xy: [23, 25]
      name: where gate B13's middle aisle meets the window walkway
    gate_b13:
      xy: [26.5, 25]
      name: gate B13
    p300_250:
      xy: [30, 25]
      name: where gate B13's east aisle meets the window walkway
  edges:
  - [cafe, p355_135]
  - [duty_free, info_desk]
  - [duty_free, p160_020]
  - [gate_b10, p050_060]
  - [gate_b10, p090_060]
  - [gate_b11, p090_250]
  - [gate_b11, p160_250]
  - [gate_b12, p355_020]
  - [gate_b12, p445_020]
  - [gate_b13, p230_250]
  - [gate_b13, p300_250]
  - [info_desk, security_exit]
  - [p015_060, p025_060]
  - [p025_060, p025_115]
  - [p025_060, p050_060]
  - [p025_115, p025_135]
  - [p025_115, p090_115]
  - [p025_135, p025_195]
  - [p025_135, p090_135]
  - [p025_195, p025_250]
  - [p025_195, p090_195]
  - [p025_250, p090_250]
  - [p090_060, p090_115]
  - [p090_060, p103_060]
  - [p090_115, p090_135]
  - [p090_115, p160_115]
  - [p090_135, p090_195]
  - [p090_135, p160_135]
  - [p090_195, p090_250]
  - [p090_195, p160_195]
  - [p135_020, p160_020]
  - [p160_020, p160_115]
  - [p160_115, p160_135]
  - [p160_115, p230_115]
  - [p160_135, p160_195]
  - [p160_135, p230_135]
  - [p160_195, p160_250]
  - [p160_195, p230_195]
  - [p160_250, p230_250]
  - [p230_115, p230_135]
  - [p230_115, p325_115]
  - [p230_115, security_exit]
  - [p230_135, p230_195]
  - [p230_135, p300_135]
  - [p230_195, p230_250]
  - [p230_195, p300_195]
  - [p265_020, p325_020]
  - [p265_020, security_exit]
  - [p300_135, p300_195]
  - [p300_135, p355_135]
  - [p300_195, p300_250]
  - [p325_020, p325_115]
  - [p325_115, p355_115]
  - [p355_020, p355_115]
  - [p355_115, p445_115]
  - [p355_135, p425_135]
  - [p405_205, restrooms]
  - [p425_135, p445_135]
  - [p425_135, restrooms]
  - [p445_020, p445_115]
  - [p445_205, restrooms]
