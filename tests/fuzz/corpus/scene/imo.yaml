# The RO-RO Deck 5 example (../ropax-deck5) as an IMO MSC.1/Circ.1533 advanced-method analysis of
# its two groups: case 1 (night) and case 2 (day), with the IMO population and response-time
# distributions (../data/imo-msc1533-population.yaml; their mu and sigma are placeholders marked
# verified: false there), in still water. Cases 3 and 4 (secondary routes) are not defined: this
# part of the deck has one way from each corridor to the lounge and no secondary route.
# Run: velos-sim batch scenes/ropax-deck5-imo --runs 50 --cases all --out OUT; velos-sim report OUT
velos_scene: 1
name: ropax-deck5-imo
description: RO-RO passenger ship, Deck 5, two groups from A and B to C; IMO advanced method, cases 1 and 2

simulation:
  dt: 0.1                # s (the advanced method asks for at most 1 s between updates)
  duration: 900          # s: the longest night response (700 s) plus the walk
  seed: 1
  sample_interval: 1.0

geometry:
  units: m
  up: z
  decks:
    - {id: 5, name: Deck 5, mesh: ../ropax-deck5/deck5.obj, z: 12.5}

topology:
  points:
    A: {deck: 5, at: [-17.0, 4.4]}
    B: {deck: 5, at: [-17.0, -4.4]}
    C: {deck: 5, at: [4.0, 0.0]}
  areas:
    - {name: lounge, kind: assembly, deck: 5, polygon: [[-6, -12], [10, -12], [10, 12], [-6, 12]]}
    - {name: lounge-entrance, kind: measurement, deck: 5, polygon: [[-6, -6], [-2, -6], [-2, 6], [-6, 6]]}

demographics: ../data/imo-msc1533-population.yaml
# How people walk on a tilted and on a moving deck (the inclination model's speed factors).
tilted_walking: ../data/walking-on-tilted-decks.yaml

minds:
  default:
    relaxation_time: 0.5
    arrival_radius: 1.0
    behaviours:
      - {kind: path_following, weight: 1.0, distance: 1.5, radius: 1.5}
      - {kind: separation, weight: 0.5, radius: 0.6}
      - {kind: containment, weight: 1.0, radius: 0.3}
      - {kind: obstacle_avoidance, weight: 0.3, distance: 1.0, radius: 0.4}
      - {kind: queue, weight: 0.3, radius: 0.7, angle: 0.5}
      - {kind: collision_avoidance, weight: 2.0, radius: 0.8, distance: 4.0}   # keep right in a counterflow: lanes (docs/model.md)

populations:
  - {name: group-A, count: 10, start: A, spread: 3.0, target: C, response: {distribution: night}}
  - {name: group-B, count: 10, start: B, spread: 3.0, target: C, response: {distribution: night}}

ship_motion:
  source: none

cases:
  case1-night: {}
  case2-day:
    populations:
      - {name: group-A, count: 10, start: A, spread: 3.0, target: C, response: {distribution: day}}
      - {name: group-B, count: 10, start: B, spread: 3.0, target: C, response: {distribution: day}}
