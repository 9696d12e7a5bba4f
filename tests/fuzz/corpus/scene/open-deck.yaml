velos_scene: 1
name: open-deck
simulation: {dt: 0.05, duration: 60, seed: 1, sample_interval: 1.0}
geometry:
  units: m
  up: z
  navmesh: {cell_size: 0.3}
  decks:
    - {id: 1, name: Open deck, mesh: ../ropax-deck5/deck5.obj, z: 0}
topology:
  points:
    spawn: {deck: 1, at: [2, 2]}
  areas:
    - {name: aft, kind: room, deck: 1, polygon: [[1, 1], [10, 1], [10, 4], [1, 4]]}
    - {name: fore, kind: assembly, deck: 1, polygon: [[17, 1], [19, 1], [19, 4], [17, 4]]}
  doors:
    - {name: D1, deck: 1, min: [12, 0], max: [12.5, 5], open: false}
minds:
  default:
    relaxation_time: 0.5
    arrival_radius: 1.0
    behaviours:
      - {kind: path_following, weight: 1.0, distance: 1.5, radius: 1.5}
      - {kind: separation, weight: 0.5, radius: 0.6}
populations:
  - {name: crowd, count: 10, start: aft, target: fore, speed: {min: 0.4, max: 0.6}}
ship_motion: {source: rao, rao: ../rao/generic-roro.csv, spectrum: jonswap, hs: 2.0, tp: 9.0, heading_deg: 90, sea_seed: 1, record_duration: 300}
cases:
  calm: {ship_motion: {source: none}}
