# Deck 5 of a RO-RO passenger ship: section 4 of the reference paper (Fig. 2).
# Two groups of passengers, 20 persons in all, walk from points A and B to point C, in still
# water and in a beam sea (Hs 4 m, Tp 11 s), with the two ship-motion models of the paper.
#
# The deck (deck5.obj, written by tools/make-ropax-deck5.py): the aft accommodation block of
# Deck 5, 30 m x 24 m, floor 12.5 m above the waterline. Aft, three blocks of cabins with two
# cabin corridors between them, 1.8 m wide, at |y| 3.5-5.3 m, from x = -20 to -6 m; forward, the
# lounge (x -6 to 10 m), the assembly station. A and B: the aft ends of the port and starboard
# corridors; C: the lounge, on the centreline. A walk of about 21 m, through the corridor and
# across the lounge; at the IMO walking speeds the slowest of 20 passengers take about 50 s.
# Frame: ship-fixed, x forward, y to port, z up, origin at P (midships, centreline, waterline).
# The ship's motion: the shipped generic RO-RO RAOs (../rao/generic-roro.csv, their model in
# their header) in a JONSWAP sea, each run starting at its own time of a 3 h record.
velos_scene: 1
name: ropax-deck5
description: RO-RO passenger ship, Deck 5, two groups from A and B to C (reference paper, section 4)

simulation:
  dt: 0.05              # s
  duration: 300         # s
  seed: 1
  sample_interval: 0.5  # s

geometry:
  units: m
  up: z
  decks:
    - {id: 5, name: Deck 5, mesh: deck5.obj, z: 12.5}

topology:
  points:
    A: {deck: 5, at: [-17.0, 4.4]}    # aft end of the port cabin corridor
    B: {deck: 5, at: [-17.0, -4.4]}   # aft end of the starboard cabin corridor
    C: {deck: 5, at: [4.0, 0.0]}      # the lounge (assembly station)
  areas:
    - {name: lounge, kind: assembly, deck: 5, polygon: [[-6, -12], [10, -12], [10, 12], [-6, 12]]}
    - {name: port-corridor, kind: measurement, deck: 5, polygon: [[-20, 3.5], [-6, 3.5], [-6, 5.3], [-20, 5.3]]}
    - {name: starboard-corridor, kind: measurement, deck: 5, polygon: [[-20, -5.3], [-6, -5.3], [-6, -3.5], [-20, -3.5]]}
    - {name: lounge-entrance, kind: measurement, deck: 5, polygon: [[-6, -6], [-2, -6], [-2, 6], [-6, 6]]}

demographics: ../data/imo-msc1533-population.yaml
# How people walk on a tilted and on a moving deck (the inclination model's speed factors).
tilted_walking: ../data/walking-on-tilted-decks.yaml

minds:
  default:
    relaxation_time: 0.5   # s
    arrival_radius: 1.0    # m
    behaviours:
      - {kind: path_following, weight: 1.0, distance: 1.5, radius: 1.5}
      - {kind: separation, weight: 0.5, radius: 0.6}
      - {kind: containment, weight: 1.0, radius: 0.3}
      - {kind: obstacle_avoidance, weight: 0.3, distance: 1.0, radius: 0.4}
      - {kind: queue, weight: 0.3, radius: 0.7, angle: 0.5}
      - {kind: collision_avoidance, weight: 2.0, radius: 0.8, distance: 4.0}   # keep right in a counterflow: lanes (docs/model.md)
      - {kind: wander, weight: 0.05, radius: 0.5, distance: 1.5, jitter: 1.0}
      - {kind: inclination, weight: 1.0}

populations:
  - {name: group-A, count: 10, start: A, spread: 3.0, target: C}
  - {name: group-B, count: 10, start: B, spread: 3.0, target: C}

ship_motion:
  source: none

# Cameras for pictures and videos (velos-capture --camera NAME; docs/capture.md).
cameras:
  port-corridor: {position: [-19.5, 4.4, 14.2], target: [-6.0, 4.4, 13.6], fov_deg: 70, frame: ship}   # down the corridor from A, at eye height
  starboard-bow: {position: [35.0, -32.0, 30.0], target: [-4.0, 0.0, 12.5], fov_deg: 40, frame: world}  # from outside the ship

cases:
  still: {}
  inclination:
    ship_motion: {source: rao, rao: ../rao/generic-roro.csv, spectrum: jonswap, hs: 4.0, tp: 11.0, heading_deg: 90,
                  sea_seed: 1, record_duration: 1800, effects: inclination}
  tipping:
    ship_motion: {source: rao, rao: ../rao/generic-roro.csv, spectrum: jonswap, hs: 4.0, tp: 11.0, heading_deg: 90,
                  sea_seed: 1, record_duration: 1800, effects: tipping}

# The IMO simplified method on the same walk (one escape route, by day): the port corridor, its
# opening into the lounge, and the lounge to C.
imo_simplified:
  case: day
  gamma_delta: 2.3                 # gamma + delta of the guidelines' worked example
  embarkation_launching_min: 30    # E + L, not known from trials
  allowed_min: 60                  # n for a ro-ro passenger ship
  route:
    - {name: port cabin corridor, kind: corridor, width: 1.8, length: 14, persons: 10}
    - {name: corridor opening into the lounge, kind: door, width: 1.8, persons: 10}
    - {name: lounge to the assembly point, kind: corridor, width: 10, length: 10, persons: 20}
