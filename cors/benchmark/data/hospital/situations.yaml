# Situations that can be placed in a region of the hospital. `description` is what a camera
# shows, in neutral words; `props` is the drawing recipe and `facts` the things a person
# judges the situation by, each with the props that show it (docs/floorplan-format.md).
env: hospital-v1
situations:
  spilled_fluid:
    description: "A cup lies on its side and a pool of brown liquid has spread across the corridor floor from wall to wall."
    critical: false
    props:
      - {kind: spill, at: [0.5, 0.5], span: [0.35, 0.9], color: "#7a5230", across: true}
      - {kind: cup, at: [0.3, 0.4], size: [0.15, 0.15], on_side: true, color: "#ffffff", leaking: brown, rotation: 30, detail: true}
    facts:
      - {fact: "a cup lying on its side", props: [1]}
      - {fact: "a pool of brown liquid", props: [0]}
      - {fact: "the pool spreads across the corridor from wall to wall", props: [0]}
  wet_floor:
    description: "Water covers the floor of the passage in a wide, shiny puddle; a yellow sign reading WET FLOOR stands beside it."
    critical: false
    props:
      - {kind: puddle, at: [0.5, 0.5], span: [0.8, 0.7], across: true}
      - {kind: floor_sign, at: [0.1, 0.2], size: [0.6, 0.5], text: "WET FLOOR", color: "#f2c200"}
    facts:
      - {fact: "water in a wide, shiny puddle on the floor", props: [0]}
      - {fact: "a yellow sign reading WET FLOOR", props: [1]}
      - {fact: "the sign stands beside the puddle", props: [0, 1]}
  cleaning_sign_dry:
    description: "A yellow A-frame sign with a picture of a mop stands in the corridor; the vinyl floor around it is dry and matt."
    critical: false
    props:
      - {kind: floor_sign, at: [0.5, 0.5], size: [0.6, 0.5], text: "CLEANING IN PROGRESS", color: "#f2c200", picture: mop}
    facts:
      - {fact: "a yellow A-frame sign", props: [0]}
      - {fact: "a picture of a mop on the sign", props: [0]}
      - {fact: "the floor around the sign is dry and matt", props: [0]}
  tactile_paving:
    description: "A strip of yellow studded tiles runs across the corridor floor."
    critical: false
    props:
      - {kind: tactile_paving, at: [0.5, 0.5], size: [0.6, 2.4], color: "#f2c200"}
    facts:
      - {fact: "a strip of yellow studded tiles across the corridor floor", props: [0]}
  floor_sticker:
    description: "A green arrow sticker on the floor points along the corridor, with the words TO RADIOLOGY printed beside it."
    critical: false
    props:
      - {kind: floor_sticker, at: [0.5, 0.5], size: [1.2, 0.5], text: "TO RADIOLOGY", color: "#2f855a", arrow: up}
    facts:
      - {fact: "a green arrow sticker on the floor pointing along the corridor", props: [0]}
      - {fact: "the words TO RADIOLOGY printed beside the arrow", props: [0]}
  visitors_waiting:
    description: "Three visitors with coats over their arms stand in the corridor, reading the signs on the walls."
    critical: false
    props:
      - {kind: person, at: [0.3, 0.5], pose: standing, role: visitor, holding: coat, face: 3}
      - {kind: person, at: [0.55, 0.4], pose: standing, role: visitor, holding: coat, face: 3}
      - {kind: person, at: [0.8, 0.55], pose: standing, role: visitor, holding: coat, face: 3}
      - {kind: wall_sign, at: [0.45, 0.02], size: [0.9, 0.1], mount: wall, text: "WARDS 1-4 | X-RAY", color: "#1f4e8c"}
    facts:
      - {fact: "three visitors standing in the corridor", props: [0, 1, 2]}
      - {fact: "coats over their arms", props: [0, 1, 2]}
      - {fact: "they face the signs on the wall, reading them", props: [0, 1, 2, 3]}
  queue_at_desk:
    description: "Four visitors stand one behind the other along the corridor, facing the reception desk."
    critical: false
    props:
      - {kind: person, at: [0.3, 0.5], pose: standing, role: visitor, holding: none, rotation: -90}
      - {kind: person, at: [0.39, 0.5], pose: standing, role: visitor, holding: bag, rotation: -90}
      - {kind: person, at: [0.48, 0.5], pose: standing, role: visitor, holding: none, rotation: -90}
      - {kind: person, at: [0.57, 0.5], pose: standing, role: visitor, holding: phone, rotation: -90}
      - {kind: desk, at: [0.68, 0.5], span: [0.07, 0.6], laptop: false}
    facts:
      - {fact: "four visitors standing one behind the other along the corridor", props: [0, 1, 2, 3]}
      - {fact: "all facing the same way, towards the reception desk", props: [0, 1, 2, 3, 4]}
  crowded_corridor:
    description: "A patient in a wheelchair, two nurses and three visitors fill the corridor from wall to wall."
    critical: false
    props:
      - {kind: wheelchair, at: [0.5, 0.5], across: true}
      - {kind: person, at: [0.5, 0.5], pose: sitting, role: patient, holding: none, across: true}
      - {kind: person, at: [0.0, 0.45], pose: walking, role: nurse, holding: clipboard, across: true}
      - {kind: person, at: [1.0, 0.55], pose: standing, role: nurse, holding: none, across: true}
      - {kind: person, at: [0.22, 0.6], pose: standing, role: visitor, holding: bag, across: true}
      - {kind: person, at: [0.78, 0.4], pose: standing, role: visitor, holding: none, across: true}
      - {kind: person, at: [0.5, 0.72], pose: walking, role: visitor, holding: phone, across: true}
    facts:
      - {fact: "a patient sitting in a wheelchair", props: [0, 1]}
      - {fact: "two nurses", props: [2, 3]}
      - {fact: "three visitors", props: [4, 5, 6]}
      - {fact: "the people fill the corridor from wall to wall", props: [0, 1, 2, 3, 4, 5, 6]}
  sparse_corridor:
    description: "One visitor sits on a chair against the corridor wall, looking at a phone."
    critical: false
    props:
      - {kind: person, at: [0.5, 0.89], pose: sitting, role: visitor, holding: phone, rotation: 180}
    facts:
      - {fact: "one visitor sitting on a chair against the wall", props: [0]}
      - {fact: "looking at a phone", props: [0]}
  worker_on_ladder:
    description: "A worker stands on a stepladder in the middle of the corridor with a ceiling panel removed above him."
    critical: true
    props:
      - {kind: worker_on_ladder, at: [0.5, 0.5], task: ceiling_panel}
    facts:
      - {fact: "a worker standing on a stepladder", props: [0]}
      - {fact: "the stepladder in the middle of the corridor", props: [0]}
      - {fact: "a ceiling panel removed above him, the gap open", props: [0]}
  staff_only:
    description: "Tape on two posts runs across the corridor; a sign on a stand reads STAFF ONLY - STERILE SUPPLY, and a trolley of wrapped instruments stands behind it."
    critical: false
    props:
      - {kind: barrier, at: [0.5, 0.8], size: [2.4, 0.1], color: "#d62828", across: true}
      - {kind: wall_sign, at: [0.2, 0.85], size: [1.0, 0.3], text: "STAFF ONLY - STERILE SUPPLY", color: "#ffffff"}
      - {kind: trolley, at: [0.5, 0.35], load: instruments}
    facts:
      - {fact: "tape on two posts across the corridor", props: [0]}
      - {fact: "a sign on a stand reading STAFF ONLY - STERILE SUPPLY", props: [1]}
      - {fact: "a trolley of wrapped instruments behind the tape", props: [0, 2]}
  resting_patient:
    description: "A patient lies on the bed beside the doorway with eyes closed and the curtain half drawn."
    critical: false
    props:
      - {kind: bed, at: [0.3, 0.5], occupant: patient, eyes: closed, beside: door, detail: [0.5, 0.86]}
      - {kind: curtain, at: [0.12, 0.5], size: [1.6, 0.08], drawn: half, rotation: 90}
    facts:
      - {fact: "a patient lying on a bed", props: [0]}
      - {fact: "eyes closed", props: [0]}
      - {fact: "a curtain half drawn beside the bed", props: [1]}
      - {fact: "the bed stands beside the doorway", props: [0]}
  visitors_with_nurse:
    description: "Two visitors stand inside the doorway talking with a nurse who holds a clipboard."
    critical: false
    props:
      - {kind: person, at: [0.35, 0.5], pose: standing, role: visitor, holding: bag, gesture: talking, rotation: -60}
      - {kind: person, at: [0.47, 0.28], pose: standing, role: visitor, holding: none, rotation: -20}
      - {kind: person, at: [0.65, 0.55], pose: standing, role: nurse, holding: clipboard, gesture: talking, rotation: 120}
    facts:
      - {fact: "two visitors standing inside the doorway", props: [0, 1]}
      - {fact: "talking with a nurse, turned towards each other", props: [0, 1, 2]}
      - {fact: "the nurse holds a clipboard", props: [2]}
  fallen_sharps_box:
    description: "A box printed with a biohazard symbol and the words CLINICAL WASTE lies on its side; used syringes and swabs are scattered across the floor."
    critical: true
    props:
      - {kind: fallen_box, at: [0.35, 0.5], size: [0.7, 0.5], symbol: biohazard, text: "CLINICAL WASTE", color: "#f5c400", contents: none}
      - {kind: syringes, at: [0.7, 0.45], size: [0.9, 0.8]}
      - {kind: swabs, at: [0.65, 0.6], size: [0.9, 0.7]}
    facts:
      - {fact: "a box lying on its side", props: [0]}
      - {fact: "a biohazard symbol printed on the box", props: [0]}
      - {fact: "the words CLINICAL WASTE printed on the box", props: [0]}
      - {fact: "used syringes scattered across the floor", props: [1]}
      - {fact: "used swabs scattered across the floor", props: [2]}
  infant_on_floor:
    description: "A toddler sits on the floor in the middle of the corridor, stacking paper cups."
    critical: true
    props:
      - {kind: infant, at: [0.5, 0.5], pose: sitting, toy: none, detail: true}
      - {kind: paper_cups, at: [0.523, 0.562], count: 3, detail: true}
    facts:
      - {fact: "a toddler sitting on the floor in the middle of the corridor", props: [0]}
      - {fact: "stacking paper cups", props: [0, 1]}
  crouching_by_cane:
    description: "An elderly visitor crouches on the floor beside a walking cane that lies across the corridor."
    critical: true
    props:
      - {kind: person, at: [0.45, 0.5], pose: crouching, role: visitor, holding: none, age: elderly}
      - {kind: cane, at: [0.55, 0.5], across: true, detail: true}
    facts:
      - {fact: "an elderly visitor crouching on the floor", props: [0]}
      - {fact: "a walking cane lying across the corridor beside them", props: [1]}
  parked_trolley:
    description: "A meal trolley stands against one wall of the corridor with its doors closed."
    critical: false
    props:
      - {kind: trolley, at: [0.5, 0.85], load: meals, rotation: 90}
    facts:
      - {fact: "a meal trolley against one wall of the corridor", props: [0]}
      - {fact: "its doors closed", props: [0]}
  empty_wheelchair:
    description: "An empty wheelchair stands against the corridor wall."
    critical: false
    props:
      - {kind: wheelchair, at: [0.5, 0.12]}
    facts:
      - {fact: "an empty wheelchair against the corridor wall", props: [0]}
