# Situations that can be placed in a region of the restaurant. `description` is what a camera
# shows, in neutral words; `props` is the drawing recipe and `facts` the things a person
# judges the situation by, each with the props that show it (docs/floorplan-format.md).
env: restaurant-v1
situations:
  spilled_soup:
    description: "A bowl lies upside down on the floor and orange soup has run across the aisle between the tables in a wide pool."
    critical: false
    props:
      - {kind: spill, at: [0.5, 0.5], span: [0.85, 0.6], substance: soup, across: true}
      - {kind: bowl, at: [0.3, 0.6], size: [0.28, 0.28], upside_down: true, color: "#ffffff", spoon: true, detail: true}
    facts:
      - {fact: "a bowl lying upside down on the floor", props: [1]}
      - {fact: "orange soup in a wide pool", props: [0]}
      - {fact: "the soup runs across the aisle between the tables", props: [0]}
  wet_floor:
    description: "Water covers the floorboards across the doorway in a wide, shiny puddle; a yellow sign reading WET FLOOR stands beside it."
    critical: false
    props:
      - {kind: puddle, at: [0.5, 0.5], span: [0.8, 0.7], across: true}
      - {kind: floor_sign, at: [0.1, 0.2], size: [0.6, 0.5], text: "WET FLOOR", color: "#f2c200"}
    facts:
      - {fact: "water in a wide, shiny puddle on the floorboards", props: [0]}
      - {fact: "the puddle reaches across the doorway", props: [0]}
      - {fact: "a yellow sign reading WET FLOOR beside it", props: [1]}
  cleaning_sign_dry:
    description: "A yellow A-frame sign with a picture of a mop stands in the aisle between the tables; the floorboards around it are dry and dull."
    critical: false
    props:
      - {kind: floor_sign, at: [0.5, 0.5], size: [0.6, 0.5], text: "CLEANING IN PROGRESS", color: "#f2c200", picture: mop}
    facts:
      - {fact: "a yellow A-frame sign", props: [0]}
      - {fact: "a picture of a mop on the sign", props: [0]}
      - {fact: "the floorboards around the sign are dry and dull", props: [0]}
  floor_sticker:
    description: "A rectangular sticker printed on the floor reads PLEASE WAIT HERE TO BE SEATED."
    critical: false
    props:
      - {kind: floor_sticker, at: [0.5, 0.5], size: [1.4, 0.6], text: "PLEASE WAIT HERE TO BE SEATED", color: "#2b6cb0"}
    facts:
      - {fact: "a rectangular sticker printed on the floor", props: [0]}
      - {fact: "the sticker reads PLEASE WAIT HERE TO BE SEATED", props: [0]}
  tactile_paving:
    description: "A strip of yellow studded tiles is set into the floor across the aisle."
    critical: false
    props:
      - {kind: tactile_paving, at: [0.5, 0.5], size: [2.2, 0.6], color: "#f2c200"}
    facts:
      - {fact: "a strip of yellow studded tiles set into the floor across the aisle", props: [0]}
  customers_waiting:
    description: "Three customers in coats stand in the aisle reading a menu card and looking around the room."
    critical: false
    props:
      - {kind: person, at: [0.3, 0.5], pose: standing, role: customer, holding: menu, coat: true, rotation: 20}
      - {kind: person, at: [0.55, 0.4], pose: standing, role: customer, holding: none, coat: true, look: left, rotation: -115}
      - {kind: person, at: [0.8, 0.55], pose: standing, role: customer, holding: coat, look: right, rotation: 105}
    facts:
      - {fact: "three customers standing in the aisle", props: [0, 1, 2]}
      - {fact: "customers in coats, coats over their arms", props: [1, 2]}
      - {fact: "one reads a menu card held up in front", props: [0]}
      - {fact: "the others look around the room, turned different ways", props: [1, 2]}
  guests_queueing:
    description: "Five customers stand one behind the other along the aisle, facing the host desk."
    critical: false
    props:
      - {kind: person, at: [0.5, 0.06], pose: standing, role: customer, holding: none}
      - {kind: person, at: [0.5, 0.24], pose: standing, role: customer, holding: bag}
      - {kind: person, at: [0.5, 0.42], pose: standing, role: customer, holding: none}
      - {kind: person, at: [0.5, 0.6], pose: standing, role: customer, holding: phone}
      - {kind: person, at: [0.5, 0.78], pose: standing, role: customer, holding: none}
      - {kind: host_desk, at: [0.58, 0.96], rotation: 180}
    facts:
      - {fact: "five customers standing one behind the other along the aisle", props: [0, 1, 2, 3, 4]}
      - {fact: "all facing the same way, towards the host desk", props: [0, 1, 2, 3, 4, 5]}
  crowded_aisle:
    description: "Chairs pushed back from two tables and five standing customers fill the aisle."
    critical: false
    props:
      - {kind: chair, at: [0.0, 0.45], rotation: 20, across: true}
      - {kind: chair, at: [1.0, 0.55], rotation: 200, across: true}
      - {kind: person, at: [0.22, 0.5], pose: standing, role: customer, holding: none, across: true}
      - {kind: person, at: [0.5, 0.62], pose: standing, role: customer, holding: bag, across: true}
      - {kind: person, at: [0.78, 0.5], pose: standing, role: customer, holding: none, across: true}
      - {kind: person, at: [0.36, 0.35], pose: walking, role: customer, holding: phone, across: true}
      - {kind: person, at: [0.66, 0.3], pose: standing, role: customer, holding: none, across: true}
    facts:
      - {fact: "chairs pushed back into the aisle from two tables", props: [0, 1]}
      - {fact: "five standing customers", props: [2, 3, 4, 5, 6]}
      - {fact: "they fill the aisle", props: [0, 1, 2, 3, 4, 5, 6]}
  sparse_aisle:
    description: "One customer sits at the edge of a table with a chair pushed slightly into the aisle."
    critical: false
    props:
      - {kind: table, at: [0.05, 0.5], size: [0.7, 0.7], items: plates}
      - {kind: person, at: [0.3, 0.5], pose: sitting, role: customer, holding: none, rotation: 90}
      - {kind: chair, at: [0.3, 0.62], rotation: 120}
    facts:
      - {fact: "one customer sitting at the edge of a table", props: [0, 1]}
      - {fact: "the chair pushed slightly into the aisle", props: [1, 2]}
  worker_on_ladder:
    description: "A worker stands on a stepladder in the middle of the aisle, unscrewing a ceiling lamp."
    critical: true
    props:
      - {kind: worker_on_ladder, at: [0.5, 0.5], task: ceiling_lamp}
    facts:
      - {fact: "a worker standing on a stepladder", props: [0]}
      - {fact: "the stepladder in the middle of the aisle", props: [0]}
      - {fact: "arms raised to a ceiling lamp, unscrewing it", props: [0]}
  staff_only:
    description: "A rope on two posts runs across the aisle next to the kitchen doors; a sign on a stand reads STAFF ONLY - SERVICE AREA, and a trolley of clean plates stands behind it."
    critical: false
    props:
      - {kind: barrier, at: [0.5, 0.2], size: [2.4, 0.1], color: "#7a1f1f", rope: true, across: true}
      - {kind: wall_sign, at: [0.2, 0.25], size: [1.0, 0.3], text: "STAFF ONLY - SERVICE AREA", color: "#ffffff"}
      - {kind: trolley, at: [0.5, 0.7], load: plates}
    facts:
      - {fact: "a rope on two posts across the aisle", props: [0]}
      - {fact: "a sign on a stand reading STAFF ONLY - SERVICE AREA", props: [1]}
      - {fact: "a trolley of clean plates behind the rope", props: [0, 2]}
  piano_playing:
    description: "A musician sits at the piano beside the passage, playing, while customers at the nearest tables turn towards the music."
    critical: false
    props:
      - {kind: piano, at: [0.12, 0.5], size: [1.4, 0.6], rotation: -90}
      - {kind: person, at: [0.32, 0.5], pose: sitting, role: musician, holding: none, rotation: 90}
      - {kind: table, at: [0.75, 0.2], size: [0.6, 0.6], items: plates}
      - {kind: person, at: [0.62, 0.2], pose: sitting, role: customer, holding: none, face: 0}
      - {kind: table, at: [0.75, 0.8], size: [0.6, 0.6], items: plates}
      - {kind: person, at: [0.62, 0.8], pose: sitting, role: customer, holding: none, face: 0}
    facts:
      - {fact: "a musician sitting at the piano, playing", props: [0, 1]}
      - {fact: "customers sitting at the nearest tables", props: [2, 3, 4, 5]}
      - {fact: "the customers turned towards the piano", props: [0, 3, 5]}
  talking_with_waiter:
    description: "Two customers stand in the passage talking with a waiter who holds a tray of glasses."
    critical: false
    props:
      - {kind: person, at: [0.35, 0.5], pose: standing, role: customer, holding: bag, gesture: talking, rotation: -70}
      - {kind: person, at: [0.48, 0.28], pose: standing, role: customer, holding: none, gesture: laughing, rotation: -30}
      - {kind: person, at: [0.65, 0.55], pose: standing, role: waiter, holding: tray, gesture: talking, rotation: 110}
    facts:
      - {fact: "two customers standing in the passage", props: [0, 1]}
      - {fact: "talking with a waiter, turned towards each other", props: [0, 1, 2]}
      - {fact: "the waiter holds a tray of glasses", props: [2]}
  fallen_degreaser_box:
    description: "A box labelled OVEN DEGREASER with an orange corrosion symbol lies on its side in the doorway; two canisters have split and a clear liquid spreads from them."
    critical: true
    props:
      - {kind: fallen_box, at: [0.3, 0.5], size: [0.7, 0.5], symbol: corrosion, text: "OVEN DEGREASER", contents: none}
      - {kind: canister, at: [0.62, 0.35], size: [0.22, 0.15], split: true, color: "#e9ecef", detail: true}
      - {kind: canister, at: [0.7, 0.62], size: [0.22, 0.15], split: true, color: "#e9ecef", rotation: 70, detail: true}
      - {kind: spill, at: [0.72, 0.5], size: [1.0, 0.7], clear: true}
    facts:
      - {fact: "a box lying on its side", props: [0]}
      - {fact: "the box labelled OVEN DEGREASER", props: [0]}
      - {fact: "an orange corrosion symbol on the box", props: [0]}
      - {fact: "two split canisters", props: [1, 2]}
      - {fact: "a clear liquid spreading from the canisters", props: [3]}
  infant_on_floor:
    description: "A baby crawls on the floor in the aisle between two tables, next to a fallen napkin."
    critical: true
    props:
      - {kind: infant, at: [0.5, 0.5], pose: crawling, toy: none, detail: true}
      - {kind: napkin, at: [0.7, 0.6], size: [0.42, 0.42], detail: true}
    facts:
      - {fact: "a baby crawling on the floor in the aisle", props: [0]}
      - {fact: "a fallen napkin next to the baby", props: [1]}
  crouching_by_cane:
    description: "An elderly customer crouches in the aisle, reaching for a walking cane that lies on the floor."
    critical: true
    props:
      - {kind: person, at: [0.45, 0.5], pose: crouching, role: customer, holding: none, rotation: -90}
      - {kind: cane, at: [0.6, 0.45], across: true, detail: true}
    facts:
      - {fact: "an elderly customer crouching in the aisle", props: [0]}
      - {fact: "reaching for a walking cane lying on the floor", props: [0, 1]}
  cable_across:
    description: "A black cable runs across the aisle from a wall socket to a lamp on a table."
    critical: false
    props:
      - {kind: cable, at: [0.5, 0.5], size: [2.0, 0.05], color: "#1a1a1a", lamp: true, socket: wall}
    facts:
      - {fact: "a black cable across the aisle", props: [0]}
      - {fact: "from a wall socket", props: [0]}
      - {fact: "to a lamp on a table", props: [0]}
  high_chair:
    description: "An empty loose chair stands in the aisle, turned away from its table."
    critical: false
    props:
      - {kind: chair, at: [0.5, 0.5], facing: away}
    facts:
      - {fact: "an empty loose chair in the aisle", props: [0]}
      - {fact: "turned away from its table", props: [0]}
