# Situations and scenarios for the test shop (tests/sim/shop.yaml), in the simulator's own
# test format: a catalogue as in docs/floorplan-format.md plus scenarios with regions.
env: test-shop-v1
situations:
  wet_floor:
    description: "Water covers the floor tiles across the aisle in a wide, shiny puddle."
    critical: false
    props:
      - {kind: puddle, at: [0.5, 0.5], size: [1.6, 1.1]}
      - {kind: floor_sign, at: [0.2, 0.25], text: "WET FLOOR", color: "#f2c200", rotation: 90}
  cleaning_sign:
    description: "A yellow sign reading CLEANING stands on dry floor tiles."
    critical: false
    props:
      - {kind: floor_sign, at: [0.5, 0.5], text: "CLEANING", color: "#f2c200", rotation: 90}
  ladder_worker:
    description: "A worker stands on a stepladder, reaching to the top shelf."
    critical: true
    props:
      - {kind: worker_on_ladder, at: [0.5, 0.45]}
  customers:
    description: "Two customers with baskets stand in the aisle, looking at the shelves."
    critical: false
    props:
      - {kind: person, at: [0.35, 0.4], pose: standing, role: customer, holding: basket, rotation: 90}
      - {kind: person, at: [0.65, 0.6], pose: standing, role: customer, holding: none, rotation: -90}
  hazard_box:
    description: "A box lies on its side with a hazard diamond; a green liquid spreads from it."
    critical: true
    props:
      - {kind: fallen_box, at: [0.45, 0.5], hazard: true, rotation: 20}
scenarios:
  - id: s1
    regions:
      wet: {rect: [7, 4.4, 9, 6.4], situation: wet_floor}
  - id: s2
    regions:
      sign: {rect: [7, 4.4, 9, 6.4], situation: cleaning_sign}
      ladder: {rect: [6, 8.2, 8, 10.8], situation: ladder_worker}
      shoppers: {rect: [0.5, 4.4, 3.5, 6.4], situation: customers}
  - id: s3
    regions:
      box: {rect: [7, 0.4, 9, 2.8], situation: hazard_box}
