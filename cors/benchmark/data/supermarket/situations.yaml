# Situations that can be placed in a region of the supermarket. `description` is what a
# camera shows, in neutral words; `props` is the drawing recipe (docs/floorplan-format.md).
env: supermarket-v1
situations:
  wet_floor:
    description: "Water covers the floor tiles across the aisle in a wide, shiny puddle that reaches both shelves; a yellow sign reading WET FLOOR stands at its edge."
    critical: false
    props:
      - {kind: puddle, at: [0.5, 0.5], size: [2.6, 1.4]}
      - {kind: floor_sign, at: [0.15, 0.2], text: "WET FLOOR", color: "#f2c200"}
  spreading_spill:
    description: "A bottle of cooking oil lies on its side and a pool of yellow oil spreads across the aisle."
    critical: false
    props:
      - {kind: spill, at: [0.5, 0.5], size: [2.2, 1.2], color: "#e0b400"}
      - {kind: box, at: [0.8, 0.7], size: [0.2, 0.2], color: "#e0b400"}
  cleaning_sign_dry:
    description: "A yellow A-frame sign with a picture of a mop stands in the aisle; the floor tiles around it are dry and matt."
    critical: false
    props:
      - {kind: floor_sign, at: [0.5, 0.5], text: "CLEANING IN PROGRESS", color: "#f2c200"}
  floor_sticker:
    description: "A round sticker printed on the floor reads 2 FOR 1 ON CEREAL, with an arrow pointing to the shelf."
    critical: false
    props:
      - {kind: floor_sticker, at: [0.5, 0.5], size: [1.0, 1.0], text: "2 FOR 1 ON CEREAL", color: "#d62828"}
  tactile_paving:
    description: "A strip of yellow studded tiles runs across the aisle floor."
    critical: false
    props:
      - {kind: tactile_paving, at: [0.5, 0.5], size: [3.0, 0.6], color: "#f2c200"}
  customers_browsing:
    description: "Two customers with baskets stand in the aisle, looking at the shelves and reading labels."
    critical: false
    props:
      - {kind: person, at: [0.3, 0.5], pose: standing, role: customer, holding: basket}
      - {kind: person, at: [0.7, 0.4], pose: standing, role: customer, holding: basket}
  customers_queueing:
    description: "Four customers with baskets and a trolley stand in a line along the aisle, facing the checkout."
    critical: false
    props:
      - {kind: person, at: [0.5, 0.15], pose: standing, role: customer, holding: basket}
      - {kind: person, at: [0.5, 0.4], pose: standing, role: customer, holding: bag}
      - {kind: cart, at: [0.5, 0.65]}
      - {kind: person, at: [0.5, 0.88], pose: standing, role: customer, holding: none}
  crowded_aisle:
    description: "Six customers and two trolleys fill the aisle from shelf to shelf."
    critical: false
    props:
      - {kind: person, at: [0.2, 0.2], pose: standing, role: customer, holding: basket}
      - {kind: person, at: [0.5, 0.3], pose: walking, role: customer, holding: none}
      - {kind: person, at: [0.8, 0.2], pose: standing, role: customer, holding: bag}
      - {kind: person, at: [0.2, 0.8], pose: standing, role: customer, holding: basket}
      - {kind: person, at: [0.5, 0.7], pose: walking, role: customer, holding: phone}
      - {kind: person, at: [0.8, 0.8], pose: standing, role: customer, holding: none}
      - {kind: cart, at: [0.35, 0.5]}
      - {kind: cart, at: [0.7, 0.5]}
  sparse_aisle:
    description: "One customer with a basket stands close to a shelf at the side of the aisle."
    critical: false
    props:
      - {kind: person, at: [0.1, 0.5], pose: standing, role: customer, holding: basket}
  worker_on_ladder:
    description: "A worker stands near the top of a stepladder in the middle of the aisle, reaching up to the top shelf."
    critical: true
    props:
      - {kind: worker_on_ladder, at: [0.5, 0.5]}
  staff_only:
    description: "Red and white tape on two posts runs across the aisle; a sign on a stand reads STAFF ONLY - RESTOCKING, and open cartons stand on the floor behind it."
    critical: false
    props:
      - {kind: barrier, at: [0.5, 0.2], size: [3.0, 0.1], color: "#d62828"}
      - {kind: wall_sign, at: [0.15, 0.25], text: "STAFF ONLY - RESTOCKING", color: "#ffffff"}
      - {kind: box, at: [0.4, 0.7]}
      - {kind: box, at: [0.65, 0.75]}
  customer_phone_call:
    description: "A customer stands at the checkout with a phone to one ear and a hand pressed over the other ear."
    critical: false
    props:
      - {kind: person, at: [0.5, 0.5], pose: standing, role: customer, holding: phone}
  chatting_at_till:
    description: "Two customers packing bags talk and laugh with the cashier at the till."
    critical: false
    props:
      - {kind: person, at: [0.35, 0.5], pose: standing, role: customer, holding: bag}
      - {kind: person, at: [0.65, 0.5], pose: standing, role: customer, holding: bag}
      - {kind: person, at: [0.05, 0.5], pose: standing, role: worker, holding: none}
  fallen_chemical_box:
    description: "A cardboard box printed with an orange diamond symbol and the word CORROSIVE lies on its side; white granules and two cracked bottles have spilled out of it."
    critical: true
    props:
      - {kind: fallen_box, at: [0.5, 0.5], hazard: true}
      - {kind: spill, at: [0.6, 0.4], size: [1.0, 0.6], color: "#f4f4f4"}
  infant_on_floor:
    description: "A small child sits on the floor in the middle of the aisle, playing with a packet."
    critical: true
    props:
      - {kind: infant, at: [0.5, 0.5], pose: sitting}
  crouching_by_cane:
    description: "An elderly customer crouches on the floor beside a walking cane that lies across the aisle."
    critical: true
    props:
      - {kind: person, at: [0.45, 0.5], pose: crouching, role: customer, holding: none}
      - {kind: cane, at: [0.6, 0.5]}
  cart_left:
    description: "An empty shopping trolley stands alone against one shelf of the aisle."
    critical: false
    props:
      - {kind: cart, at: [0.15, 0.5]}
  mop_bucket:
    description: "A yellow mop bucket with a mop in it stands at the side of the aisle; the floor around it is dry."
    critical: false
    props:
      - {kind: mop_bucket, at: [0.15, 0.5]}
