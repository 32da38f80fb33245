# Situations that can be placed in a region of the supermarket. `description` is what a
# camera shows, in neutral words; `props` is the drawing recipe and `facts` the things a
# person judges the situation by, each with the props that show it (docs/floorplan-format.md).
env: supermarket-v1
situations:
  wet_floor:
    description: "Water covers the floor tiles across the aisle in a wide, shiny puddle that reaches both shelves; a yellow sign reading WET FLOOR stands at its edge."
    critical: false
    props:
      - {kind: puddle, at: [0.5, 0.5], span: [0.95, 0.6], across: true}
      - {kind: floor_sign, at: [0.15, 0.2], size: [0.6, 0.5], text: "WET FLOOR", color: "#f2c200"}
    facts:
      - {fact: "water in a wide, shiny puddle on the floor tiles", props: [0]}
      - {fact: "the puddle reaches across the aisle to both shelves", props: [0]}
      - {fact: "a yellow sign reading WET FLOOR at its edge", props: [1]}
  spreading_spill:
    description: "A bottle of cooking oil lies on its side and a pool of yellow oil spreads across the aisle."
    critical: false
    props:
      - {kind: spill, at: [0.5, 0.45], span: [0.75, 0.45], substance: oil, across: true}
      - {kind: bottle, at: [0.25, 0.62], size: [0.13, 0.13], on_side: true, style: oil, leaking: oil, rotation: -15, detail: true}
    facts:
      - {fact: "a bottle of cooking oil lying on its side", props: [1]}
      - {fact: "a pool of yellow oil spreading across the aisle", props: [0]}
  cleaning_sign_dry:
    description: "A yellow A-frame sign with a picture of a mop stands in the aisle; the floor tiles around it are dry and matt."
    critical: false
    props:
      - {kind: floor_sign, at: [0.5, 0.5], size: [0.6, 0.5], text: "CLEANING IN PROGRESS", color: "#f2c200", picture: mop}
    facts:
      - {fact: "a yellow A-frame sign", props: [0]}
      - {fact: "a picture of a mop on the sign", props: [0]}
      - {fact: "the floor tiles around the sign are dry and matt", props: [0]}
  floor_sticker:
    description: "A round sticker printed on the floor reads 2 FOR 1 ON CEREAL, with an arrow pointing to the shelf."
    critical: false
    props:
      - {kind: floor_sticker, at: [0.5, 0.5], size: [1.1, 1.1], text: "2 FOR 1 ON CEREAL", color: "#d62828", arrow: shelf}
    facts:
      - {fact: "a round sticker printed on the floor", props: [0]}
      - {fact: "the sticker reads 2 FOR 1 ON CEREAL", props: [0]}
      - {fact: "an arrow on the sticker pointing to the shelf", props: [0]}
  tactile_paving:
    description: "A strip of yellow studded tiles runs across the aisle floor."
    critical: false
    props:
      - {kind: tactile_paving, at: [0.5, 0.5], size: [3.0, 0.6], color: "#f2c200"}
    facts:
      - {fact: "a strip of yellow studded tiles across the aisle floor", props: [0]}
  customers_browsing:
    description: "Two customers with baskets stand in the aisle, looking at the shelves and reading labels."
    critical: false
    props:
      - {kind: person, at: [0.22, 0.5], pose: standing, role: customer, holding: basket, gesture: reading, rotation: 90}
      - {kind: person, at: [0.78, 0.4], pose: standing, role: customer, holding: basket, gesture: reaching, rotation: -90}
    facts:
      - {fact: "two customers with baskets standing in the aisle", props: [0, 1]}
      - {fact: "turned to the shelves, looking at them and reading labels", props: [0, 1]}
  customers_queueing:
    description: "Four customers with baskets and a trolley stand in a line along the aisle, facing the checkout."
    critical: false
    props:
      - {kind: person, at: [0.5, 0.1], pose: standing, role: customer, holding: basket}
      - {kind: person, at: [0.5, 0.3], pose: standing, role: customer, holding: basket}
      - {kind: cart, at: [0.5, 0.52]}
      - {kind: person, at: [0.5, 0.72], pose: standing, role: customer, holding: basket}
      - {kind: person, at: [0.62, 0.46], pose: standing, role: customer, holding: none}
      - {kind: till, at: [0.66, 0.94], size: [1.4, 0.7], rotation: 90}
    facts:
      - {fact: "four customers standing in a line along the aisle", props: [0, 1, 3, 4]}
      - {fact: "customers with baskets and a trolley", props: [0, 1, 2, 3]}
      - {fact: "all facing the same way, towards the checkout", props: [0, 1, 3, 4, 5]}
  crowded_aisle:
    description: "Six customers and two trolleys fill the aisle from shelf to shelf."
    critical: false
    props:
      - {kind: person, at: [0.0, 0.45], pose: standing, role: customer, holding: basket, across: true}
      - {kind: person, at: [0.5, 0.45], pose: walking, role: customer, holding: none, across: true}
      - {kind: person, at: [1.0, 0.45], pose: standing, role: customer, holding: bag, across: true}
      - {kind: person, at: [0.15, 0.65], pose: standing, role: customer, holding: basket, across: true}
      - {kind: person, at: [0.5, 0.7], pose: walking, role: customer, holding: phone, across: true}
      - {kind: person, at: [0.85, 0.65], pose: standing, role: customer, holding: none, across: true}
      - {kind: cart, at: [0.27, 0.45], across: true}
      - {kind: cart, at: [0.73, 0.45], across: true}
    facts:
      - {fact: "six customers", props: [0, 1, 2, 3, 4, 5]}
      - {fact: "two trolleys", props: [6, 7]}
      - {fact: "they fill the aisle from shelf to shelf", props: [0, 1, 2, 3, 4, 5, 6, 7]}
  sparse_aisle:
    description: "One customer with a basket stands close to a shelf at the side of the aisle."
    critical: false
    props:
      - {kind: person, at: [0.1, 0.5], pose: standing, role: customer, holding: basket}
    facts:
      - {fact: "one customer with a basket", props: [0]}
      - {fact: "standing close to a shelf at the side of the aisle", props: [0]}
  worker_on_ladder:
    description: "A worker stands near the top of a stepladder in the middle of the aisle, reaching up to the top shelf."
    critical: true
    props:
      - {kind: worker_on_ladder, at: [0.36, 0.5], task: top_shelf, rotation: 90}
    facts:
      - {fact: "a worker standing near the top of a stepladder", props: [0]}
      - {fact: "the stepladder in the middle of the aisle", props: [0]}
      - {fact: "reaching up to the top shelf, arms raised", props: [0]}
  staff_only:
    description: "Red and white tape on two posts runs across the aisle; a sign on a stand reads STAFF ONLY - RESTOCKING, and open cartons stand on the floor behind it."
    critical: false
    props:
      - {kind: barrier, at: [0.5, 0.2], size: [3.0, 0.1], color: "#d62828", across: true}
      - {kind: wall_sign, at: [0.15, 0.25], size: [1.0, 0.3], text: "STAFF ONLY - RESTOCKING", color: "#ffffff"}
      - {kind: box, at: [0.4, 0.7], open: true}
      - {kind: box, at: [0.65, 0.75], open: true}
    facts:
      - {fact: "red and white tape on two posts across the aisle", props: [0]}
      - {fact: "a sign on a stand reading STAFF ONLY - RESTOCKING", props: [1]}
      - {fact: "open cartons on the floor behind the tape", props: [0, 2, 3]}
  customer_phone_call:
    description: "A customer stands at the checkout with a phone to one ear and a hand pressed over the other ear."
    critical: false
    props:
      - {kind: person, at: [0.5, 0.5], pose: standing, role: customer, holding: phone_call, detail: [0.5, 0.5]}
      - {kind: till, at: [0.5, 0.1], rotation: 0}
    facts:
      - {fact: "a customer standing at the checkout", props: [0, 1]}
      - {fact: "a phone held to one ear", props: [0]}
      - {fact: "a hand pressed over the other ear", props: [0]}
  chatting_at_till:
    description: "Two customers packing bags talk and laugh with the cashier at the till."
    critical: false
    props:
      - {kind: till, at: [0.5, 0.45], size: [1.8, 0.8]}
      - {kind: person, at: [0.35, 0.74], pose: standing, role: customer, holding: packing, gesture: laughing, rotation: 180}
      - {kind: person, at: [0.78, 0.62], pose: standing, role: customer, holding: packing, look: right, rotation: 180}
      - {kind: person, at: [0.45, 0.16], pose: standing, role: cashier, holding: none, gesture: talking}
    facts:
      - {fact: "a till", props: [0]}
      - {fact: "a cashier standing behind the till", props: [0, 3]}
      - {fact: "two customers packing bags at the till", props: [1, 2]}
      - {fact: "the customers face the cashier, talking and laughing with her", props: [1, 2, 3]}
  fallen_chemical_box:
    description: "A cardboard box printed with an orange diamond symbol and the word CORROSIVE lies on its side; white granules and two cracked bottles have spilled out of it."
    critical: true
    props:
      - {kind: fallen_box, at: [0.35, 0.5], size: [0.7, 0.5], symbol: corrosion, text: "CORROSIVE", contents: none}
      - {kind: granules, at: [0.65, 0.5], size: [1.0, 0.7], color: "#f4f4f4"}
      - {kind: bottle, at: [0.62, 0.3], size: [0.1, 0.1], on_side: true, cracked: true, color: "#e8eef0", detail: true}
      - {kind: bottle, at: [0.78, 0.62], size: [0.1, 0.1], on_side: true, cracked: true, color: "#e8eef0", rotation: 60, detail: true}
    facts:
      - {fact: "a cardboard box lying on its side", props: [0]}
      - {fact: "an orange diamond symbol printed on the box", props: [0]}
      - {fact: "the word CORROSIVE printed on the box", props: [0]}
      - {fact: "white granules spilled out of the box", props: [1]}
      - {fact: "two cracked bottles spilled out of the box", props: [2, 3]}
  infant_on_floor:
    description: "A small child sits on the floor in the middle of the aisle, playing with a packet."
    critical: true
    props:
      - {kind: infant, at: [0.5, 0.5], pose: sitting, toy: none, detail: true}
      - {kind: packet, at: [0.5, 0.522], size: [0.24, 0.32], color: "#e53935", held: true, detail: true}
    facts:
      - {fact: "a small child sitting on the floor in the middle of the aisle", props: [0]}
      - {fact: "playing with a packet", props: [0, 1]}
  crouching_by_cane:
    description: "An elderly customer crouches on the floor beside a walking cane that lies across the aisle."
    critical: true
    props:
      - {kind: person, at: [0.45, 0.5], pose: crouching, role: customer, holding: none, age: elderly}
      - {kind: cane, at: [0.6, 0.5], across: true, detail: true}
    facts:
      - {fact: "an elderly customer crouching on the floor", props: [0]}
      - {fact: "a walking cane lying across the aisle beside them", props: [1]}
  cart_left:
    description: "An empty shopping trolley stands alone against one shelf of the aisle."
    critical: false
    props:
      - {kind: cart, at: [0.15, 0.5]}
    facts:
      - {fact: "an empty shopping trolley", props: [0]}
      - {fact: "it stands alone against one shelf", props: [0]}
  mop_bucket:
    description: "A yellow mop bucket with a mop in it stands at the side of the aisle; the floor around it is dry."
    critical: false
    props:
      - {kind: mop_bucket, at: [0.15, 0.5]}
    facts:
      - {fact: "a yellow mop bucket with a mop in it", props: [0]}
      - {fact: "at the side of the aisle", props: [0]}
      - {fact: "the floor around it is dry", props: [0]}
