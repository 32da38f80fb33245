# Benchmark v2's floor plan: v1's with the environment id -v2.
# Hospital floor: three east-west corridors and four north-south ones around rooms, the
# nurse station and a waiting area; wards A, B and C on the north side (ward A with two
# doors); an entrance hall on the south side joined to the south corridor by three passages.
# The `map` at the end is generated from `aisles` (cors bench regen hospital).
id: hospital-v2
name: Hospital
size: [40, 28]
floor: {color: "#dfe6e8", tile: 0.5}
walls:
  - {from: [0, 0], to: [40, 0], height: 3.0, thickness: 0.2}
  - {from: [40, 0], to: [40, 28], height: 3.0, thickness: 0.2}
  - {from: [40, 28], to: [0, 28], height: 3.0, thickness: 0.2}
  - {from: [0, 28], to: [0, 0], height: 3.0, thickness: 0.2}
  # the entrance hall wall, with passages at x = 8, 20 and 32
  - {from: [0, 3.8], to: [7, 3.8], height: 3.0, thickness: 0.2}
  - {from: [9, 3.8], to: [19, 3.8], height: 3.0, thickness: 0.2}
  - {from: [21, 3.8], to: [31, 3.8], height: 3.0, thickness: 0.2}
  - {from: [33, 3.8], to: [40, 3.8], height: 3.0, thickness: 0.2}
  # the ward wall, with doors at x = 4 and 10 (ward A), 20 (ward B) and 32 (ward C)
  - {from: [0, 20.4], to: [3, 20.4], height: 3.0, thickness: 0.2}
  - {from: [5, 20.4], to: [9, 20.4], height: 3.0, thickness: 0.2}
  - {from: [11, 20.4], to: [19, 20.4], height: 3.0, thickness: 0.2}
  - {from: [21, 20.4], to: [31, 20.4], height: 3.0, thickness: 0.2}
  - {from: [33, 20.4], to: [40, 20.4], height: 3.0, thickness: 0.2}
  - {from: [14.4, 20.4], to: [14.4, 28], height: 3.0, thickness: 0.2}
  - {from: [26.6, 20.4], to: [26.6, 28], height: 3.0, thickness: 0.2}
  # rooms between the corridors: the pharmacy, the treatment room, the lift block, the staff room
  - {from: [5.4, 6.4], to: [12.6, 6.4], height: 3.0, thickness: 0.2}
  - {from: [12.6, 6.4], to: [12.6, 10.6], height: 3.0, thickness: 0.2}
  - {from: [12.6, 10.6], to: [5.4, 10.6], height: 3.0, thickness: 0.2}
  - {from: [5.4, 10.6], to: [5.4, 6.4], height: 3.0, thickness: 0.2}
  - {from: [27.4, 6.4], to: [34.6, 6.4], height: 3.0, thickness: 0.2}
  - {from: [34.6, 6.4], to: [34.6, 10.6], height: 3.0, thickness: 0.2}
  - {from: [34.6, 10.6], to: [27.4, 10.6], height: 3.0, thickness: 0.2}
  - {from: [27.4, 10.6], to: [27.4, 6.4], height: 3.0, thickness: 0.2}
  - {from: [8.0, 13.4], to: [12.6, 13.4], height: 3.0, thickness: 0.2}
  - {from: [12.6, 13.4], to: [12.6, 17.6], height: 3.0, thickness: 0.2}
  - {from: [12.6, 17.6], to: [8.0, 17.6], height: 3.0, thickness: 0.2}
  - {from: [8.0, 17.6], to: [8.0, 13.4], height: 3.0, thickness: 0.2}
  - {from: [27.4, 13.4], to: [34.6, 13.4], height: 3.0, thickness: 0.2}
  - {from: [34.6, 13.4], to: [34.6, 17.6], height: 3.0, thickness: 0.2}
  - {from: [34.6, 17.6], to: [27.4, 17.6], height: 3.0, thickness: 0.2}
  - {from: [27.4, 17.6], to: [27.4, 13.4], height: 3.0, thickness: 0.2}
zones:
  - {id: entrance_hall, name: "the entrance hall", rect: [0, 0, 40, 3.8], floor: "#d0d4d6"}
  - {id: corridors, name: "the corridors", rect: [0, 3.8, 40, 20.4], floor: "#dfe6e8"}
  - {id: pharmacy, name: "the pharmacy", rect: [5.4, 6.4, 12.6, 10.6], floor: "#c9d3d6"}
  - {id: treatment_room, name: "the treatment room", rect: [27.4, 6.4, 34.6, 10.6], floor: "#c9d3d6"}
  - {id: staff_room, name: "the staff room", rect: [27.4, 13.4, 34.6, 17.6], floor: "#c9d3d6"}
  - {id: waiting_area, name: "the waiting area", rect: [14.6, 13.4, 25.4, 17.6], floor: "#e8e0cf"}
  - {id: ward_a, name: "ward A", rect: [0, 20.4, 14.4, 28], floor: "#e9eef0"}
  - {id: ward_b, name: "ward B", rect: [14.4, 20.4, 26.6, 28], floor: "#e9eef0"}
  - {id: ward_c, name: "ward C", rect: [26.6, 20.4, 40, 28], floor: "#e9eef0"}
furniture:
  - {id: nurse_desk, kind: desk, rect: [16.0, 9.6, 24.0, 10.4], height: 1.1, label: "the nurse station"}
  - {id: nurse_cabinets, kind: cabinet, rect: [16.0, 6.6, 24.0, 7.2], height: 1.9, label: "the supply cabinets"}
  - {id: lift_1, kind: lift, rect: [5.6, 13.6, 7.8, 15.4], height: 3.0, label: "lift 1"}
  - {id: lift_2, kind: lift, rect: [5.6, 15.6, 7.8, 17.4], height: 3.0, label: "lift 2"}
  - {id: bench_sw, kind: bench, rect: [15.6, 13.6, 18.8, 14.2], height: 0.45, label: "the west benches"}
  - {id: bench_se, kind: bench, rect: [21.2, 13.6, 24.4, 14.2], height: 0.45, label: "the east benches"}
  - {id: bench_n, kind: bench, rect: [16.0, 16.8, 24.0, 17.4], height: 0.45}
  - {id: bed_a1, kind: bed, rect: [1.6, 24.8, 3.4, 27.4], height: 0.6, label: "bed A1"}
  - {id: bed_a2, kind: bed, rect: [6.1, 24.8, 7.9, 27.4], height: 0.6, label: "bed A2"}
  - {id: bed_a3, kind: bed, rect: [11.1, 24.8, 12.9, 27.4], height: 0.6, label: "bed A3"}
  - {id: bed_b1, kind: bed, rect: [15.1, 24.8, 16.9, 27.4], height: 0.6, label: "bed B1"}
  - {id: bed_b2, kind: bed, rect: [17.1, 24.8, 18.9, 27.4], height: 0.6, label: "bed B2"}
  - {id: bed_b3, kind: bed, rect: [22.1, 24.8, 23.9, 27.4], height: 0.6, label: "bed B3"}
  - {id: bed_b4, kind: bed, rect: [24.1, 24.8, 25.9, 27.4], height: 0.6, label: "bed B4"}
  - {id: bed_c1, kind: bed, rect: [27.1, 24.8, 28.9, 27.4], height: 0.6, label: "bed C1"}
  - {id: bed_c2, kind: bed, rect: [29.1, 24.8, 30.9, 27.4], height: 0.6, label: "bed C2"}
  - {id: bed_c3, kind: bed, rect: [34.1, 24.8, 35.9, 27.4], height: 0.6, label: "bed C3"}
  - {id: bed_c4, kind: bed, rect: [37.1, 24.8, 38.9, 27.4], height: 0.6, label: "bed C4"}
  - {id: reception, kind: desk, rect: [22.0, 0.3, 26.0, 0.7], height: 1.1, label: "the reception desk"}
  - {id: hall_plant, kind: plant, rect: [36.6, 0.6, 37.6, 1.6], height: 1.4, label: "the potted palm"}
  - {id: vending, kind: cabinet, rect: [3.2, 0.2, 4.8, 0.6], height: 1.8, label: "the vending machines"}
  - {id: info_board, kind: cabinet, rect: [13.2, 0.2, 14.8, 0.5], height: 1.8, label: "the information board"}
  - {id: fire_exit_w, kind: door, rect: [0, 4.4, 0.2, 5.6], label: "the west fire exit"}
  - {id: fire_exit_e, kind: door, rect: [39.8, 4.4, 40, 5.6], label: "the east fire exit"}
  - {id: main_door, kind: door, rect: [19, 0, 21, 0.2]}
  - {id: ward_a_door_1, kind: door, rect: [3, 20.3, 5, 20.5]}
  - {id: ward_a_door_2, kind: door, rect: [9, 20.3, 11, 20.5]}
  - {id: ward_b_door, kind: door, rect: [19, 20.3, 21, 20.5]}
  - {id: ward_c_door, kind: door, rect: [31, 20.3, 33, 20.5]}
signs:
  - {text: "WARD A", at: [7, 20.6], height: 2.4, width: 1.4}
  - {text: "WARD B", at: [20, 20.6], height: 2.4, width: 1.4}
  - {text: "WARD C", at: [32, 20.6], height: 2.4, width: 1.4}
  - {text: "PHARMACY", at: [9, 10.8], height: 2.2, width: 1.6}
  - {text: "LIFTS", at: [5.5, 15.5], height: 2.4, width: 1.0}
landmarks:
  - {id: entrance, name: "the entrance", at: [20, 1.2]}
  - {id: reception, name: "the reception desk", at: [24, 1.2]}
  - {id: pharmacy, name: "the pharmacy", at: [9, 12]}
  - {id: nurse_station, name: "the nurse station", at: [20, 12]}
  - {id: treatment_room, name: "the treatment room", at: [31, 12]}
  - {id: lifts, name: "the lifts", at: [4, 15.5]}
  - {id: waiting_area, name: "the waiting area", at: [20, 15.5]}
  - {id: ward_a, name: "ward A", at: [7, 23.5]}
  - {id: ward_b, name: "ward B", at: [20, 23.5]}
  - {id: ward_c, name: "ward C", at: [32, 23.5]}
aisles:
  - {name: "the south corridor", from: [2, 5], to: [38, 5]}
  - {name: "the middle corridor", from: [4, 12], to: [36, 12], stops: [9, 20, 31]}
  - {name: "the north corridor", from: [2, 19], to: [38, 19]}
  - {name: "the west corridor", from: [4, 5], to: [4, 19], stops: [8.5, 15.5]}
  - {name: "corridor 2", from: [14, 5], to: [14, 19], stops: [8.5]}
  - {name: "corridor 3", from: [26, 5], to: [26, 19], stops: [8.5]}
  - {name: "the east corridor", from: [36, 5], to: [36, 19], stops: [8.5, 15.5]}
  - {name: "the waiting area", from: [14, 15.5], to: [26, 15.5], stops: [18, 20, 22]}
  - {name: "the entrance hall", from: [4, 1.2], to: [36, 1.2], stops: [14, 24]}
  - {name: "the west passage", from: [8, 1.2], to: [8, 5]}
  - {name: "the main passage", from: [20, 1.2], to: [20, 5]}
  - {name: "the east passage", from: [32, 1.2], to: [32, 5]}
  - {name: "the first door of ward A", from: [4, 19], to: [4, 23.5]}
  - {name: "the second door of ward A", from: [10, 19], to: [10, 23.5]}
  - {name: "the door of ward B", from: [20, 19], to: [20, 23.5]}
  - {name: "the door of ward C", from: [32, 19], to: [32, 23.5]}
  - {name: "ward A", from: [2.5, 23.5], to: [12, 23.5], stops: [7]}
  - {name: "ward B", from: [16, 23.5], to: [25, 23.5], stops: [18, 23]}
  - {name: "ward C", from: [28, 23.5], to: [38, 23.5], stops: [30, 35]}
map:
  places:
    p040_012:
      xy: [4, 1.2]
      name: the entrance hall by the vending machines
    p080_012:
      xy: [8, 1.2]
      name: where the entrance hall meets the west passage
    p140_012:
      xy: [14, 1.2]
      name: the entrance hall by the information board
    entrance:
      xy: [20, 1.2]
      name: the entrance
    reception:
      xy: [24, 1.2]
      name: the reception desk
    p320_012:
      xy: [32, 1.2]
      name: where the entrance hall meets the east passage
    p360_012:
      xy: [36, 1.2]
      name: the entrance hall by the potted palm
    p020_050:
      xy: [2, 5]
      name: the south corridor by the west fire exit
    p040_050:
      xy: [4, 5]
      name: where the south corridor meets the west corridor
    p080_050:
      xy: [8, 5]
      name: where the south corridor meets the west passage
    p140_050:
      xy: [14, 5]
      name: where the south corridor meets corridor 2
    p200_050:
      xy: [20, 5]
      name: where the south corridor meets the main passage
    p260_050:
      xy: [26, 5]
      name: where the south corridor meets corridor 3
    p320_050:
      xy: [32, 5]
      name: where the south corridor meets the east passage
    p360_050:
      xy: [36, 5]
      name: where the south corridor meets the east corridor
    p380_050:
      xy: [38, 5]
      name: the south corridor by the east fire exit
    p040_085:
      xy: [4, 8.5]
      name: the west corridor by the pharmacy
    p140_085:
      xy: [14, 8.5]
      name: corridor 2 by the nurse station
    p260_085:
      xy: [26, 8.5]
      name: corridor 3 by the nurse station
    p360_085:
      xy: [36, 8.5]
      name: the east corridor by the treatment room
    p040_120:
      xy: [4, 12]
      name: where the middle corridor meets the west corridor
    pharmacy:
      xy: [9, 12]
      name: the pharmacy
    p140_120:
      xy: [14, 12]
      name: where the middle corridor meets corridor 2
    nurse_station:
      xy: [20, 12]
      name: the nurse station
    p260_120:
      xy: [26, 12]
      name: where the middle corridor meets corridor 3
    treatment_room:
      xy: [31, 12]
      name: the treatment room
    p360_120:
      xy: [36, 12]
      name: where the middle corridor meets the east corridor
    lifts:
      xy: [4, 15.5]
      name: the lifts
    p140_155:
      xy: [14, 15.5]
      name: where corridor 2 meets the waiting area
    p180_155:
      xy: [18, 15.5]
      name: the waiting area by the west benches
    waiting_area:
      xy: [20, 15.5]
      name: the waiting area
    p220_155:
      xy: [22, 15.5]
      name: the waiting area by the east benches
    p260_155:
      xy: [26, 15.5]
      name: where corridor 3 meets the waiting area
    p360_155:
      xy: [36, 15.5]
      name: the east corridor by the staff room
    p020_190:
      xy: [2, 19]
      name: the north corridor by ward A
    p040_190:
      xy: [4, 19]
      name: where the north corridor meets the west corridor
    p100_190:
      xy: [10, 19]
      name: where the north corridor meets the second door of ward A
    p140_190:
      xy: [14, 19]
      name: where the north corridor meets corridor 2
    p200_190:
      xy: [20, 19]
      name: where the north corridor meets the door of ward B
    p260_190:
      xy: [26, 19]
      name: where the north corridor meets corridor 3
    p320_190:
      xy: [32, 19]
      name: where the north corridor meets the door of ward C
    p360_190:
      xy: [36, 19]
      name: where the north corridor meets the east corridor
    p380_190:
      xy: [38, 19]
      name: the north corridor by ward C
    p025_235:
      xy: [2.5, 23.5]
      name: ward A by bed A1
    p040_235:
      xy: [4, 23.5]
      name: where the first door of ward A meets ward A
    ward_a:
      xy: [7, 23.5]
      name: ward A
    p100_235:
      xy: [10, 23.5]
      name: where the second door of ward A meets ward A
    p120_235:
      xy: [12, 23.5]
      name: ward A by bed A3
    p160_235:
      xy: [16, 23.5]
      name: ward B by bed B1
    p180_235:
      xy: [18, 23.5]
      name: ward B by bed B2
    ward_b:
      xy: [20, 23.5]
      name: ward B
    p230_235:
      xy: [23, 23.5]
      name: ward B by bed B3
    p250_235:
      xy: [25, 23.5]
      name: ward B by bed B4
    p280_235:
      xy: [28, 23.5]
      name: ward C by bed C1
    p300_235:
      xy: [30, 23.5]
      name: ward C by bed C2
    ward_c:
      xy: [32, 23.5]
      name: ward C
    p350_235:
      xy: [35, 23.5]
      name: ward C by bed C3
    p380_235:
      xy: [38, 23.5]
      name: ward C by bed C4
  edges:
  - [entrance, p140_012]
  - [entrance, p200_050]
  - [entrance, reception]
  - [lifts, p040_120]
  - [lifts, p040_190]
  - [nurse_station, p140_120]
  - [nurse_station, p260_120]
  - [p020_050, p040_050]
  - [p020_190, p040_190]
  - [p025_235, p040_235]
  - [p040_012, p080_012]
  - [p040_050, p040_085]
  - [p040_050, p080_050]
  - [p040_085, p040_120]
  - [p040_120, pharmacy]
  - [p040_190, p040_235]
  - [p040_190, p100_190]
  - [p040_235, ward_a]
  - [p080_012, p080_050]
  - [p080_012, p140_012]
  - [p080_050, p140_050]
  - [p100_190, p100_235]
  - [p100_190, p140_190]
  - [p100_235, p120_235]
  - [p100_235, ward_a]
  - [p140_050, p140_085]
  - [p140_050, p200_050]
  - [p140_085, p140_120]
  - [p140_120, p140_155]
  - [p140_120, pharmacy]
  - [p140_155, p140_190]
  - [p140_155, p180_155]
  - [p140_190, p200_190]
  - [p160_235, p180_235]
  - [p180_155, waiting_area]
  - [p180_235, ward_b]
  - [p200_050, p260_050]
  - [p200_190, p260_190]
  - [p200_190, ward_b]
  - [p220_155, p260_155]
  - [p220_155, waiting_area]
  - [p230_235, p250_235]
  - [p230_235, ward_b]
  - [p260_050, p260_085]
  - [p260_050, p320_050]
  - [p260_085, p260_120]
  - [p260_120, p260_155]
  - [p260_120, treatment_room]
  - [p260_155, p260_190]
  - [p260_190, p320_190]
  - [p280_235, p300_235]
  - [p300_235, ward_c]
  - [p320_012, p320_050]
  - [p320_012, p360_012]
  - [p320_012, reception]
  - [p320_050, p360_050]
  - [p320_190, p360_190]
  - [p320_190, ward_c]
  - [p350_235, p380_235]
  - [p350_235, ward_c]
  - [p360_050, p360_085]
  - [p360_050, p380_050]
  - [p360_085, p360_120]
  - [p360_120, p360_155]
  - [p360_120, treatment_room]
  - [p360_155, p360_190]
  - [p360_190, p380_190]
