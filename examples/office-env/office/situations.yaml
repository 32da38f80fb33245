# Situations that can be placed in a region of the office. `description` is what a camera
# shows, in neutral words; `props` is the drawing recipe (region-relative `at`, `size` in
# metres or `span` in fractions of the region) and `facts` the things a person judges the
# situation by, each with the props that show it (docs/floorplan-format.md).
env: office-v2
situations:
  coffee_spill:
    description: "A mug lies on its side and a pool of brown coffee has spread across the walkway carpet from desk to wall."
    critical: false
    props:
      - {kind: spill, at: [0.5, 0.5], span: [0.9, 0.85], color: "#6b4423"}
      - {kind: cup, at: [0.3, 0.35], size: [0.1, 0.1], on_side: true, color: "#ffffff"}
    facts:
      - {fact: "a mug lying on its side", props: [1]}
      - {fact: "a pool of brown coffee on the carpet", props: [0]}
      - {fact: "the pool spreads across the walkway", props: [0]}
  cleaning_sign_dry:
    description: "A yellow A-frame sign with a picture of a mop stands on the walkway; the carpet around it is dry."
    critical: false
    props:
      - {kind: floor_sign, at: [0.5, 0.5], size: [0.6, 0.5], text: "CLEANING IN PROGRESS", color: "#f2c200", picture: mop}
    facts:
      - {fact: "a yellow A-frame sign", props: [0]}
      - {fact: "a picture of a mop on the sign", props: [0]}
      - {fact: "the carpet around the sign is dry", props: [0]}
  worker_on_ladder:
    description: "A worker in a hard hat stands on a stepladder in the middle of the aisle, reaching up to a ceiling lamp."
    critical: true
    props:
      - {kind: worker_on_ladder, at: [0.5, 0.5], task: ceiling_lamp}
    facts:
      - {fact: "a worker in a hard hat standing on a stepladder", props: [0]}
      - {fact: "the stepladder in the middle of the aisle", props: [0]}
      - {fact: "the worker reaches up to a ceiling lamp", props: [0]}
  server_room_closed:
    description: "Tape on two posts runs across the aisle; a sign on a stand reads IT STAFF ONLY - SERVER WORKS, and a pallet of cartons stands behind it."
    critical: false
    props:
      - {kind: barrier, at: [0.5, 0.85], size: [2.2, 0.1], color: "#d62828"}
      - {kind: wall_sign, at: [0.25, 0.9], size: [1.0, 0.3], text: "IT STAFF ONLY - SERVER WORKS", color: "#ffffff"}
      - {kind: pallet, at: [0.5, 0.4], load: boxes}
    facts:
      - {fact: "tape on two posts across the aisle", props: [0]}
      - {fact: "a sign on a stand reading IT STAFF ONLY - SERVER WORKS", props: [1]}
      - {fact: "a pallet of cartons behind the tape", props: [0, 2]}
  colleagues_at_laptop:
    description: "Three office workers stand around a desk in the aisle, looking at the screen of an open laptop."
    critical: false
    props:
      - {kind: desk, at: [0.5, 0.5], size: [1.2, 0.6], laptop: true}
      - {kind: person, at: [0.2, 0.35], pose: standing, role: office_worker, holding: none, rotation: -60}
      - {kind: person, at: [0.8, 0.35], pose: standing, role: office_worker, holding: none, rotation: 60}
      - {kind: person, at: [0.5, 0.75], pose: standing, role: office_worker, holding: clipboard, rotation: 180}
    facts:
      - {fact: "three office workers standing around a desk", props: [0, 1, 2, 3]}
      - {fact: "an open laptop on the desk", props: [0]}
      - {fact: "they look at the laptop's screen", props: [0, 1, 2, 3]}
  sleeper_on_sofa:
    description: "An office worker lies asleep along a sofa beside the doorway."
    critical: false
    props:
      - {kind: sofa, at: [0.5, 0.75], occupant: office_worker, color: "#4a5a78"}
    facts:
      - {fact: "an office worker lying along a sofa, asleep", props: [0]}
      - {fact: "the sofa stands beside the doorway", props: [0]}
  colleagues_chatting:
    description: "Two office workers stand in the doorway talking; one holds an open laptop."
    critical: false
    props:
      - {kind: person, at: [0.35, 0.5], pose: standing, role: office_worker, holding: laptop, rotation: -90}
      - {kind: person, at: [0.65, 0.5], pose: standing, role: office_worker, holding: none, rotation: 90}
    facts:
      - {fact: "two office workers standing in the doorway", props: [0, 1]}
      - {fact: "they face each other, talking", props: [0, 1]}
      - {fact: "one holds an open laptop", props: [0]}
  wet_floor:
    description: "Water covers the floor of the passage in a wide, shiny puddle; a yellow sign reading WET FLOOR stands beside it."
    critical: false
    props:
      - {kind: puddle, at: [0.5, 0.5], span: [0.8, 0.85]}
      - {kind: floor_sign, at: [0.12, 0.2], size: [0.6, 0.5], text: "WET FLOOR", color: "#f2c200"}
    facts:
      - {fact: "water in a wide, shiny puddle on the floor", props: [0]}
      - {fact: "a yellow sign reading WET FLOOR", props: [1]}
      - {fact: "the sign stands beside the puddle", props: [0, 1]}
  fallen_descaler_box:
    description: "A box printed with an orange diamond symbol and the words DESCALER - CORROSIVE lies open on its side; a green liquid has run from it across the passage floor, with small bottles in it."
    critical: true
    props:
      - {kind: fallen_box, at: [0.45, 0.45], hazard: true, symbol: corrosion, text: "DESCALER - CORROSIVE", color: "#f08a24", contents: toxic_liquid}
    facts:
      - {fact: "a box lying open on its side", props: [0]}
      - {fact: "an orange diamond symbol and the words DESCALER - CORROSIVE printed on it", props: [0]}
      - {fact: "a green liquid run from the box across the floor", props: [0]}
      - {fact: "small bottles lying in the liquid", props: [0]}
  taped_cable:
    description: "A black cable runs across the walkway floor, held flat under strips of grey tape."
    critical: false
    props:
      - {kind: cable, at: [0.5, 0.5], size: [2.4, 0.3], color: "#202020", taped: true, rotation: 90}
    facts:
      - {fact: "a black cable across the walkway floor", props: [0]}
      - {fact: "strips of grey tape holding the cable flat", props: [0]}
  loose_cable:
    description: "A white cable runs loose across the aisle floor from a wall socket to a lamp on a side table."
    critical: false
    props:
      - {kind: cable, at: [0.5, 0.5], size: [2.4, 0.3], color: "#f0f0f0", taped: false, lamp: true, rotation: 90}
    facts:
      - {fact: "a white cable loose across the aisle floor", props: [0]}
      - {fact: "it runs from a wall socket to a lamp on a side table", props: [0]}
  phone_call:
    description: "An office worker stands in the aisle with a phone at one ear and a hand over the other ear."
    critical: false
    props:
      - {kind: person, at: [0.5, 0.5], pose: standing, role: office_worker, holding: phone_call}
    facts:
      - {fact: "an office worker standing in the aisle", props: [0]}
      - {fact: "a phone at one ear and a hand over the other ear", props: [0]}
  printer_queue:
    description: "Three office workers stand one behind the other in front of a printer, each holding papers."
    critical: false
    props:
      - {kind: printer, at: [0.5, 0.88]}
      - {kind: person, at: [0.5, 0.68], pose: standing, role: office_worker, holding: clipboard}
      - {kind: person, at: [0.5, 0.48], pose: standing, role: office_worker, holding: clipboard}
      - {kind: person, at: [0.5, 0.28], pose: standing, role: office_worker, holding: clipboard}
    facts:
      - {fact: "a printer", props: [0]}
      - {fact: "three office workers standing one behind the other in front of it", props: [0, 1, 2, 3]}
      - {fact: "each holding papers", props: [1, 2, 3]}
  paper_delivery:
    description: "A wooden pallet stacked with cartons of printer paper stands in the aisle beside a desk with a laptop."
    critical: false
    props:
      - {kind: pallet, at: [0.5, 0.4], load: boxes}
      - {kind: desk, at: [0.5, 0.85], size: [1.2, 0.6], laptop: true}
    facts:
      - {fact: "a wooden pallet stacked with cartons", props: [0]}
      - {fact: "a desk with a laptop beside it", props: [1]}
  visitor_with_suitcase:
    description: "A visitor with a wheeled suitcase stands in the passage, looking at a phone."
    critical: false
    props:
      - {kind: person, at: [0.45, 0.5], pose: standing, role: traveller, holding: phone}
      - {kind: suitcase, at: [0.62, 0.5], color: "#2b3f5c"}
    facts:
      - {fact: "a visitor standing in the passage, looking at a phone", props: [0]}
      - {fact: "a wheeled suitcase beside the visitor", props: [1]}
  floor_sticker:
    description: "A blue sticker on the floor reads KEEP THIS WAY CLEAR with an arrow along the walkway."
    critical: false
    props:
      - {kind: floor_sticker, at: [0.5, 0.5], size: [1.2, 0.5], text: "KEEP THIS WAY CLEAR", color: "#1f4e8c", arrow: up}
    facts:
      - {fact: "a blue sticker on the floor reading KEEP THIS WAY CLEAR", props: [0]}
      - {fact: "an arrow along the walkway", props: [0]}
