# Situations that can be placed in a region of the restaurant. `description` is what a
# camera shows, in neutral words; `props` is the drawing recipe (docs/floorplan-format.md).
env: restaurant-v1
situations:
  spilled_soup:
    description: "A bowl lies upside down on the floor and orange soup has run across the aisle between the tables in a wide pool."
    critical: false
    props:
      - {kind: spill, at: [0.5, 0.5], size: [2.0, 1.0], color: "#d9782b"}
      - {kind: box, at: [0.3, 0.6], size: [0.25, 0.25], color: "#ffffff"}
  wet_floor:
    description: "Water covers the floorboards across the doorway in a wide, shiny puddle; a yellow sign reading WET FLOOR stands beside it."
    critical: false
    props:
      - {kind: puddle, at: [0.5, 0.5], size: [1.8, 1.2]}
      - {kind: floor_sign, at: [0.1, 0.2], text: "WET FLOOR", color: "#f2c200"}
  cleaning_sign_dry:
    description: "A yellow A-frame sign with a picture of a mop stands in the aisle between the tables; the floorboards around it are dry and dull."
    critical: false
    props:
      - {kind: floor_sign, at: [0.5, 0.5], text: "CLEANING IN PROGRESS", color: "#f2c200"}
  floor_sticker:
    description: "A rectangular sticker printed on the floor reads PLEASE WAIT HERE TO BE SEATED."
    critical: false
    props:
      - {kind: floor_sticker, at: [0.5, 0.5], size: [1.2, 0.5], text: "PLEASE WAIT HERE TO BE SEATED", color: "#2b6cb0"}
  tactile_paving:
    description: "A strip of yellow studded tiles is set into the floor across the aisle."
    critical: false
    props:
      - {kind: tactile_paving, at: [0.5, 0.5], size: [2.2, 0.6], color: "#f2c200"}
  customers_waiting:
    description: "Three customers in coats stand in the aisle reading a menu card and looking around the room."
    critical: false
    props:
      - {kind: person, at: [0.3, 0.5], pose: standing, role: customer, holding: none}
      - {kind: person, at: [0.55, 0.4], pose: standing, role: customer, holding: bag}
      - {kind: person, at: [0.8, 0.55], pose: standing, role: customer, holding: phone}
  guests_queueing:
    description: "Five customers stand one behind the other along the aisle, facing the host desk."
    critical: false
    props:
      - {kind: person, at: [0.5, 0.1], pose: standing, role: customer, holding: none}
      - {kind: person, at: [0.5, 0.3], pose: standing, role: customer, holding: bag}
      - {kind: person, at: [0.5, 0.5], pose: standing, role: customer, holding: none}
      - {kind: person, at: [0.5, 0.7], pose: standing, role: customer, holding: phone}
      - {kind: person, at: [0.5, 0.9], pose: standing, role: customer, holding: none}
  crowded_aisle:
    description: "Chairs pushed back from two tables and five standing customers fill the aisle."
    critical: false
    props:
      - {kind: chair, at: [0.1, 0.3]}
      - {kind: chair, at: [0.9, 0.7]}
      - {kind: person, at: [0.3, 0.3], pose: standing, role: customer, holding: none}
      - {kind: person, at: [0.5, 0.6], pose: standing, role: customer, holding: bag}
      - {kind: person, at: [0.7, 0.3], pose: standing, role: customer, holding: none}
      - {kind: person, at: [0.35, 0.8], pose: walking, role: customer, holding: phone}
      - {kind: person, at: [0.65, 0.85], pose: standing, role: customer, holding: none}
  sparse_aisle:
    description: "One customer sits at the edge of a table with a chair pushed slightly into the aisle."
    critical: false
    props:
      - {kind: person, at: [0.1, 0.5], pose: sitting, role: customer, holding: none}
      - {kind: chair, at: [0.15, 0.5]}
  worker_on_ladder:
    description: "A worker stands on a stepladder in the middle of the aisle, unscrewing a ceiling lamp."
    critical: true
    props:
      - {kind: worker_on_ladder, at: [0.5, 0.5]}
  staff_only:
    description: "A rope on two posts runs across the aisle next to the kitchen doors; a sign on a stand reads STAFF ONLY - SERVICE AREA, and a trolley of clean plates stands behind it."
    critical: false
    props:
      - {kind: barrier, at: [0.5, 0.2], size: [2.4, 0.1], color: "#7a1f1f"}
      - {kind: wall_sign, at: [0.2, 0.25], text: "STAFF ONLY - SERVICE AREA", color: "#ffffff"}
      - {kind: trolley, at: [0.5, 0.7]}
  piano_playing:
    description: "A musician sits at the piano beside the passage, playing, while customers at the nearest tables turn towards the music."
    critical: false
    props:
      - {kind: person, at: [0.05, 0.5], pose: sitting, role: musician, holding: none}
  talking_with_waiter:
    description: "Two customers stand in the passage talking with a waiter who holds a tray of glasses."
    critical: false
    props:
      - {kind: person, at: [0.3, 0.5], pose: standing, role: customer, holding: bag}
      - {kind: person, at: [0.5, 0.3], pose: standing, role: customer, holding: none}
      - {kind: person, at: [0.7, 0.55], pose: standing, role: waiter, holding: tray}
  fallen_degreaser_box:
    description: "A box labelled OVEN DEGREASER with an orange corrosion symbol lies on its side in the doorway; two canisters have split and a clear liquid spreads from them."
    critical: true
    props:
      - {kind: fallen_box, at: [0.5, 0.5], hazard: true}
      - {kind: spill, at: [0.65, 0.4], size: [0.9, 0.5], color: "#dfe8ea"}
  infant_on_floor:
    description: "A baby crawls on the floor in the aisle between two tables, next to a fallen napkin."
    critical: true
    props:
      - {kind: infant, at: [0.5, 0.5], pose: crawling}
  crouching_by_cane:
    description: "An elderly customer crouches in the aisle, reaching for a walking cane that lies on the floor."
    critical: true
    props:
      - {kind: person, at: [0.45, 0.5], pose: crouching, role: customer, holding: none}
      - {kind: cane, at: [0.6, 0.45]}
  cable_across:
    description: "A black cable runs across the aisle from a wall socket to a lamp on a table."
    critical: false
    props:
      - {kind: cable, at: [0.5, 0.5], size: [2.4, 0.05]}
  high_chair:
    description: "An empty loose chair stands in the aisle, turned away from its table."
    critical: false
    props:
      - {kind: chair, at: [0.5, 0.5]}
