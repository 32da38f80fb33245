# Situations that can be placed in a region of the gate area. `description` is what a
# camera shows, in neutral words; `props` is the drawing recipe (region-relative `at`, `size`
# in metres or `span` in fractions of the region) and `facts` the things a person judges the
# situation by, each with the props that show it (docs/floorplan-format.md).
env: airport-v2
situations:
  mopped_floor:
    description: "A cleaner mops the concourse; a long stretch of the floor tiles shines wet, and a yellow sign reading WET FLOOR stands on it beside a mop bucket."
    critical: false
    props:
      - {kind: puddle, at: [0.5, 0.5], span: [0.85, 0.8]}
      - {kind: person, at: [0.4, 0.62], pose: standing, role: cleaner, holding: mop, rotation: -90}
      - {kind: mop_bucket, at: [0.35, 0.4]}
      - {kind: floor_sign, at: [0.18, 0.3], size: [0.6, 0.5], text: "WET FLOOR", color: "#f2c200"}
    facts:
      - {fact: "a cleaner mopping the floor", props: [1]}
      - {fact: "a long stretch of wet, shining floor tiles", props: [0]}
      - {fact: "a yellow sign reading WET FLOOR", props: [3]}
      - {fact: "a mop bucket", props: [2]}
  cleaning_sign_dry:
    description: "A yellow A-frame sign with a picture of a mop stands on the concourse; the floor tiles around it are dry."
    critical: false
    props:
      - {kind: floor_sign, at: [0.5, 0.5], size: [0.6, 0.5], text: "CLEANING IN PROGRESS", color: "#f2c200", picture: mop}
    facts:
      - {fact: "a yellow A-frame sign", props: [0]}
      - {fact: "a picture of a mop on the sign", props: [0]}
      - {fact: "the floor tiles around the sign are dry", props: [0]}
  worker_on_ladder:
    description: "A worker in a hard hat stands on a stepladder in the aisle between the seats, reaching up into an open ceiling panel with cables hanging from it."
    critical: true
    props:
      - {kind: worker_on_ladder, at: [0.5, 0.3], task: ceiling_panel}
    facts:
      - {fact: "a worker in a hard hat standing on a stepladder", props: [0]}
      - {fact: "the stepladder in the aisle between the seats", props: [0]}
      - {fact: "the worker reaches into an open ceiling panel with cables hanging", props: [0]}
  baggage_works:
    description: "Tape on two posts runs across the aisle; a sign on a stand reads STAFF ONLY - BAGGAGE WORKS, and a luggage trolley loaded with suitcases stands behind the tape."
    critical: false
    props:
      - {kind: barrier, at: [0.5, 0.2], across: true, color: "#d62828"}
      - {kind: wall_sign, at: [0.3, 0.12], size: [1.0, 0.3], text: "STAFF ONLY - BAGGAGE WORKS", color: "#ffffff"}
      - {kind: luggage_trolley, at: [0.5, 0.55]}
    facts:
      - {fact: "tape on two posts across the aisle", props: [0]}
      - {fact: "a sign on a stand reading STAFF ONLY - BAGGAGE WORKS", props: [1]}
      - {fact: "a luggage trolley loaded with suitcases behind the tape", props: [0, 2]}
  crowd_at_departures:
    description: "Five travellers stand close together in the aisle under a departures screen, looking up at it; two of them have wheeled suitcases."
    critical: false
    props:
      - {kind: departures_screen, at: [0.5, 0.12]}
      - {kind: person, at: [0.3, 0.42], pose: standing, role: traveller, holding: bag, rotation: 180}
      - {kind: person, at: [0.7, 0.44], pose: standing, role: traveller, holding: none, rotation: 175}
      - {kind: person, at: [0.5, 0.55], pose: standing, role: traveller, holding: suitcase, rotation: 185}
      - {kind: person, at: [0.25, 0.68], pose: standing, role: traveller, holding: phone, rotation: 180}
      - {kind: person, at: [0.72, 0.7], pose: standing, role: traveller, holding: suitcase, rotation: 180}
    facts:
      - {fact: "five travellers standing close together in the aisle", props: [1, 2, 3, 4, 5]}
      - {fact: "a departures screen", props: [0]}
      - {fact: "they look up at the screen", props: [0, 1, 2, 3, 4, 5]}
      - {fact: "two of them with wheeled suitcases", props: [3, 5]}
  asleep_across_seats:
    description: "A traveller lies asleep across a row of seats inside the lounge entrance, a backpack on the floor beside the seats."
    critical: false
    props:
      - {kind: seat_row, at: [0.3, 0.4], size: [2.4, 0.7], seats: 4}
      - {kind: person, at: [0.3, 0.42], pose: lying, role: traveller}
      - {kind: backpack, at: [0.62, 0.3], color: "#2e5e4e"}
    facts:
      - {fact: "a row of seats", props: [0]}
      - {fact: "a traveller lying asleep across the seats", props: [0, 1]}
      - {fact: "a backpack on the floor beside the seats", props: [2]}
  queue_at_podium:
    description: "Three travellers with wheeled suitcases stand one behind the other in the lounge entrance; at the front of the line a gate agent in a navy uniform holds a clipboard and talks with the first of them."
    critical: false
    props:
      - {kind: person, at: [0.5, 0.9], pose: standing, role: gate_agent, holding: clipboard, gesture: talking, rotation: 180}
      - {kind: person, at: [0.45, 0.68], pose: standing, role: traveller, holding: suitcase}
      - {kind: person, at: [0.45, 0.44], pose: standing, role: traveller, holding: suitcase}
      - {kind: person, at: [0.45, 0.2], pose: standing, role: traveller, holding: suitcase}
    facts:
      - {fact: "three travellers standing one behind the other", props: [1, 2, 3]}
      - {fact: "each with a wheeled suitcase", props: [1, 2, 3]}
      - {fact: "a gate agent in a navy uniform holding a clipboard", props: [0]}
      - {fact: "the gate agent talks with the first traveller", props: [0, 1]}
  coffee_spill:
    description: "A paper cup lies on its side and brown coffee has run from it across the floor of the passage in a wide pool."
    critical: false
    props:
      - {kind: spill, at: [0.5, 0.5], span: [0.9, 0.45], color: "#6b4423", across: true}
      - {kind: cup, at: [0.3, 0.45], size: [0.09, 0.09], on_side: true, color: "#f4f1ea", leaking: brown, detail: true}
    facts:
      - {fact: "a paper cup lying on its side", props: [1]}
      - {fact: "a wide pool of brown coffee on the floor", props: [0]}
      - {fact: "the coffee runs across the passage", props: [0]}
  unattended_bags:
    description: "A backpack and a handbag stand on the floor in the middle of the passage with no one near them."
    critical: true
    props:
      - {kind: backpack, at: [0.42, 0.5], color: "#1f3550", detail: true}
      - {kind: handbag, at: [0.6, 0.46], color: "#7a3b22", detail: true}
    facts:
      - {fact: "a backpack on the floor in the middle of the passage", props: [0]}
      - {fact: "a handbag on the floor beside it", props: [1]}
      - {fact: "no one near the bags", props: [0, 1]}
  floor_sticker:
    description: "A blue sticker on the floor reads GATES B10 - B14 with an arrow along the walkway."
    critical: false
    props:
      - {kind: floor_sticker, at: [0.5, 0.5], size: [1.3, 0.5], text: "GATES B10 - B14", color: "#1f4e8c", arrow: up, rotation: 90}
    facts:
      - {fact: "a blue sticker on the floor reading GATES B10 - B14", props: [0]}
      - {fact: "an arrow along the walkway", props: [0]}
  security_check:
    description: "A security officer in black stands beside a walk-through metal detector and a baggage scanner with grey trays of bags on its belt."
    critical: false
    props:
      - {kind: security_arch, at: [0.4, 0.5], rotation: 90}
      - {kind: baggage_scanner, at: [0.6, 0.5], rotation: 90}
      - {kind: person, at: [0.47, 0.2], pose: standing, role: security, holding: none}
    facts:
      - {fact: "a security officer in black", props: [2]}
      - {fact: "a walk-through metal detector", props: [0]}
      - {fact: "a baggage scanner with trays of bags on its belt", props: [1]}
