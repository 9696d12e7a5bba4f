# A multi-user session on Deck 5 of the RO-RO passenger ship (the mesh of ../ropax-deck5): the two
# groups of the reference paper's example walk from A and B to the lounge (C), but the door at the
# forward end of the port cabin corridor (D3) is closed, so group A cannot leave its corridor
# until a crew member opens it. Passengers, crew and designers join with velos-client
# (docs/sessions.md); avatars appear at `spawn`, in the lounge.
velos_scene: 1
name: ropax-deck5-session
description: Deck 5, two groups to the lounge, the port corridor's door closed until the crew opens it

simulation:
  dt: 0.05              # s
  duration: 180         # s
  seed: 1
  sample_interval: 0.5  # s

geometry:
  units: m
  up: z
  decks:
    - {id: 5, name: Deck 5, mesh: ../ropax-deck5/deck5.obj, z: 12.5}

topology:
  points:
    A: {deck: 5, at: [-17.0, 4.4]}      # aft end of the port cabin corridor
    B: {deck: 5, at: [-17.0, -4.4]}     # aft end of the starboard cabin corridor
    C: {deck: 5, at: [4.0, 0.0]}        # the lounge (assembly station)
    spawn: {deck: 5, at: [6.0, 6.0]}    # where avatars appear
  areas:
    - {name: lounge, kind: assembly, deck: 5, polygon: [[-6, -12], [10, -12], [10, 12], [-6, 12]]}
  doors:
    # Across the forward ends of the cabin corridors, where they open into the lounge.
    - {name: D3, deck: 5, min: [-7.0, 3.4], max: [-6.4, 5.4], open: false}
    - {name: D4, deck: 5, min: [-7.0, -5.4], max: [-6.4, -3.4], open: true}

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
  - {name: group-A, count: 8, start: A, spread: 3.0, target: C}
  - {name: group-B, count: 8, start: B, spread: 3.0, target: C}

ship_motion:
  source: none

cases:
  still: {}
  # For velos-soak (docs/soak.md): an hour, so that the soak's own clock ends the session. Door D3
  # stays closed, so group A waits at it and the session does not finish by everyone arriving.
  soak:
    simulation: {duration: 3600}
  # For "and in head seas?": a designer changes the sea state or the heading while it runs.
  beam-sea:
    ship_motion: {source: rao, rao: ../rao/generic-roro.csv, spectrum: jonswap, hs: 4.0, tp: 11.0, heading_deg: 90,
                  sea_seed: 1, record_duration: 600, effects: tipping}
