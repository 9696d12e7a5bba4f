# The hazard example (docs/hazards.md): 40 passengers in a lounge leave by its forward exit, the
# nearer one. Case fire: a fire closes the forward exit corridor 3 s after the alarm, before anyone
# reaches it; everyone replans to the aft exit. Case smoke: smoke fills the forward corridor
# instead (visibility 2 m) at 8 s: who is in it walks on, slower; the others turn back. Case
# flooding: the ship lists to 10 deg in 20 s and everyone walks slower on the tilted deck. Case
# water: 0.3 m of water in the forward corridor. Case clear: no hazard.
#
# The deck (deck.obj, written by tools/make-hazard-fire.py): a lounge 24 m x 12 m (x -12..12,
# y -6..6) with an exit corridor 2 m wide and 10 m long at each end, on the centreline.
# Frame: ship-fixed, x forward, y to port, z up.
velos_scene: 1
name: hazard-fire
description: A lounge with two exits; a fire closes the nearer one mid-run (docs/hazards.md)

simulation:
  dt: 0.05              # s
  duration: 120         # s
  seed: 1
  sample_interval: 0.5  # s

geometry:
  units: m
  up: z
  decks:
    - {id: 1, name: Lounge deck, mesh: deck.obj, z: 6.0}

topology:
  areas:
    - {name: start, kind: room, deck: 1, polygon: [[-2, -5], [6, -5], [6, 5], [-2, 5]]}
    - {name: exit-fwd, kind: exit, deck: 1, polygon: [[20, -1], [22, -1], [22, 1], [20, 1]]}
    - {name: exit-aft, kind: exit, deck: 1, polygon: [[-22, -1], [-20, -1], [-20, 1], [-22, 1]]}

minds:
  default:
    relaxation_time: 0.5   # s
    arrival_radius: 0.8    # m
    behaviours:
      - {kind: path_following, weight: 1.0, distance: 1.5, radius: 1.5}
      - {kind: separation, weight: 0.5, radius: 0.6}
      - {kind: containment, weight: 1.0, radius: 0.3}
      - {kind: obstacle_avoidance, weight: 0.3, distance: 1.0, radius: 0.4}
      - {kind: queue, weight: 0.3, radius: 0.7, angle: 0.5}
      - {kind: collision_avoidance, weight: 2.0, radius: 0.8, distance: 4.0}

populations:
  - {name: passengers, count: 40, start: start, target: exit-fwd, fallback_targets: [exit-aft],
     demographics: false, speed: {min: 1.0, max: 1.4}}

ship_motion:
  source: none

# How people walk on a tilted deck (the flooding case's inclination model).
tilted_walking: ../data/walking-on-tilted-decks.yaml

# The forward exit corridor, where the fire is (fire.csv) or its smoke (smoke.csv).
hazards:
  zones:
    - {name: fwd-corridor, deck: 1, min: [13.0, -1.2], max: [19.0, 1.2]}

cases:
  clear: {}
  fire:
    hazards: {timeline: fire.csv}
  smoke:
    hazards: {timeline: smoke.csv}
  water:  # 0.3 m of standing water in the forward corridor: people wade through it, slower
    hazards: {timeline: water.csv}
  flooding:  # the list grows to 10 deg in 20 s (flooding.csv); the inclination model slows everyone
    hazards: {flooding: flooding.csv}
    ship_motion: {source: none, effects: inclination}
