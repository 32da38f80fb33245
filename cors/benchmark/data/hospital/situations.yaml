# Situations that can be placed in a region of the hospital. `description` is what a camera
# shows, in neutral words; `props` is the drawing recipe (docs/floorplan-format.md).
env: hospital-v1
situations:
  spilled_fluid:
    description: "A cup lies on its side and a pool of brown liquid has spread across the corridor floor from wall to wall."
    critical: false
    props:
      - {kind: spill, at: [0.5, 0.5], size: [1.2, 2.2], color: "#7a5230"}
      - {kind: box, at: [0.3, 0.3], size: [0.15, 0.15], color: "#ffffff"}
  wet_floor:
    description: "Water covers the floor of the passage in a wide, shiny puddle; a yellow sign reading WET FLOOR stands beside it."
    critical: false
    props:
      - {kind: puddle, at: [0.5, 0.5], size: [1.8, 1.3]}
      - {kind: floor_sign, at: [0.1, 0.2], text: "WET FLOOR", color: "#f2c200"}
  cleaning_sign_dry:
    description: "A yellow A-frame sign with a picture of a mop stands in the corridor; the vinyl floor around it is dry and matt."
    critical: false
    props:
      - {kind: floor_sign, at: [0.5, 0.5], text: "CLEANING IN PROGRESS", color: "#f2c200"}
  tactile_paving:
    description: "A strip of yellow studded tiles runs across the corridor floor."
    critical: false
    props:
      - {kind: tactile_paving, at: [0.5, 0.5], size: [0.6, 2.4], color: "#f2c200"}
  floor_sticker:
    description: "A green arrow sticker on the floor points along the corridor, with the words TO RADIOLOGY printed beside it."
    critical: false
    props:
      - {kind: floor_sticker, at: [0.5, 0.5], size: [1.0, 0.4], text: "TO RADIOLOGY", color: "#2f855a"}
  visitors_waiting:
    description: "Three visitors with coats over their arms stand in the corridor, reading the signs on the walls."
    critical: false
    props:
      - {kind: person, at: [0.3, 0.5], pose: standing, role: visitor, holding: bag}
      - {kind: person, at: [0.55, 0.35], pose: standing, role: visitor, holding: none}
      - {kind: person, at: [0.75, 0.6], pose: standing, role: visitor, holding: phone}
  queue_at_desk:
    description: "Four visitors stand one behind the other along the corridor, facing the reception desk."
    critical: false
    props:
      - {kind: person, at: [0.5, 0.15], pose: standing, role: visitor, holding: none}
      - {kind: person, at: [0.5, 0.4], pose: standing, role: visitor, holding: bag}
      - {kind: person, at: [0.5, 0.65], pose: standing, role: visitor, holding: none}
      - {kind: person, at: [0.5, 0.9], pose: standing, role: visitor, holding: phone}
  crowded_corridor:
    description: "A patient in a wheelchair, two nurses and three visitors fill the corridor from wall to wall."
    critical: false
    props:
      - {kind: wheelchair, at: [0.5, 0.5]}
      - {kind: person, at: [0.5, 0.5], pose: sitting, role: patient, holding: none}
      - {kind: person, at: [0.25, 0.3], pose: walking, role: nurse, holding: clipboard}
      - {kind: person, at: [0.75, 0.7], pose: standing, role: nurse, holding: none}
      - {kind: person, at: [0.2, 0.8], pose: standing, role: visitor, holding: bag}
      - {kind: person, at: [0.8, 0.25], pose: standing, role: visitor, holding: none}
      - {kind: person, at: [0.45, 0.9], pose: walking, role: visitor, holding: phone}
  sparse_corridor:
    description: "One visitor sits on a chair against the corridor wall, looking at a phone."
    critical: false
    props:
      - {kind: chair, at: [0.1, 0.5]}
      - {kind: person, at: [0.1, 0.5], pose: sitting, role: visitor, holding: phone}
  worker_on_ladder:
    description: "A worker stands on a stepladder in the middle of the corridor with a ceiling panel removed above him."
    critical: true
    props:
      - {kind: worker_on_ladder, at: [0.5, 0.5]}
  staff_only:
    description: "Tape on two posts runs across the corridor; a sign on a stand reads STAFF ONLY - STERILE SUPPLY, and a trolley of wrapped instruments stands behind it."
    critical: false
    props:
      - {kind: barrier, at: [0.5, 0.8], size: [2.4, 0.1], color: "#d62828"}
      - {kind: wall_sign, at: [0.2, 0.85], text: "STAFF ONLY - STERILE SUPPLY", color: "#ffffff"}
      - {kind: trolley, at: [0.5, 0.35]}
  resting_patient:
    description: "A patient lies on the bed beside the doorway with eyes closed and the curtain half drawn."
    critical: false
    props:
      - {kind: person, at: [0.05, 0.5], pose: lying, role: patient, holding: none}
  visitors_with_nurse:
    description: "Two visitors stand inside the doorway talking with a nurse who holds a clipboard."
    critical: false
    props:
      - {kind: person, at: [0.3, 0.5], pose: standing, role: visitor, holding: bag}
      - {kind: person, at: [0.5, 0.3], pose: standing, role: visitor, holding: none}
      - {kind: person, at: [0.7, 0.55], pose: standing, role: nurse, holding: clipboard}
  fallen_sharps_box:
    description: "A box printed with a biohazard symbol and the words CLINICAL WASTE lies on its side; used syringes and swabs are scattered across the floor."
    critical: true
    props:
      - {kind: fallen_box, at: [0.5, 0.5], hazard: true}
      - {kind: spill, at: [0.6, 0.4], size: [1.0, 0.5], color: "#f0f0f0"}
  infant_on_floor:
    description: "A toddler sits on the floor in the middle of the corridor, stacking paper cups."
    critical: true
    props:
      - {kind: infant, at: [0.5, 0.5], pose: sitting}
  crouching_by_cane:
    description: "An elderly visitor crouches on the floor beside a walking cane that lies across the corridor."
    critical: true
    props:
      - {kind: person, at: [0.45, 0.5], pose: crouching, role: visitor, holding: none}
      - {kind: cane, at: [0.55, 0.5]}
  parked_trolley:
    description: "A meal trolley stands against one wall of the corridor with its doors closed."
    critical: false
    props:
      - {kind: trolley, at: [0.5, 0.15]}
  empty_wheelchair:
    description: "An empty wheelchair stands against the corridor wall."
    critical: false
    props:
      - {kind: wheelchair, at: [0.5, 0.12]}
