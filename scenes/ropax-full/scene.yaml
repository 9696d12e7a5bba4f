# A whole generic RO-PAX: 180 m, four passenger decks joined by four stairways, 2,000 persons,
# the four cases of the IMO advanced method (MSC.1/Circ.1533, Annex 3).
# Written by: python3 tools/make-ropax-full.py (the layout, the placement of the persons and
# their sources: that script's header). Do not edit by hand: change the script and run it again.
# Run: velos-sim batch scenes/ropax-full --runs 50 --cases all --out OUT; velos-sim report OUT
velos_scene: 1
name: ropax-full
description: generic RO-PAX, 180 m, decks 5-8, 4 stairways, 1,800 passengers and 200 crew to two assembly stations; IMO advanced method, cases 1-4

simulation: {dt: 0.1, duration: 1500, seed: 1, sample_interval: 2.0, stair_flow: true}

geometry:
  units: m
  up: z
  wall_height: 2.5
  decks:
    - {id: 5, name: Deck 5 - cabins, mesh: deck-5.obj, z: 12.5}
    - {id: 6, name: Deck 6 - cabins, mesh: deck-6.obj, z: 15.3}
    - {id: 7, name: Deck 7 - public spaces and assembly stations, mesh: deck-7.obj, z: 18.1}
    - {id: 8, name: Deck 8 - cabins and crew, mesh: deck-8.obj, z: 20.9}

topology:
  areas:
    - {name: aft-station, kind: assembly, deck: 7, polygon: [[-90.0, -12.0], [-66.0, -12.0], [-66.0, 12.0], [-90.0, 12.0]]}
    - {name: fwd-station, kind: assembly, deck: 7, polygon: [[66.0, -12.0], [90.0, -12.0], [90.0, 12.0], [66.0, 12.0]]}
    - {name: restaurant, kind: room, deck: 7, polygon: [[-59.3, -11.5], [-24.7, -11.5], [-24.7, 11.5], [-59.3, 11.5]]}
    - {name: atrium-aft, kind: room, deck: 7, polygon: [[-17.3, -7.5], [-0.5, -7.5], [-0.5, 7.5], [-17.3, 7.5]]}
    - {name: atrium-fwd, kind: room, deck: 7, polygon: [[0.5, -7.5], [17.3, -7.5], [17.3, 7.5], [0.5, 7.5]]}
    - {name: lounge, kind: room, deck: 7, polygon: [[24.7, -6.5], [59.3, -6.5], [59.3, 6.5], [24.7, 6.5]]}
    - {name: galley, kind: room, deck: 7, polygon: [[26.4, -11.6], [57.6, -11.6], [57.6, -7.6000000000000005], [26.4, -7.6000000000000005]]}
    - {name: cabins-5-outp-84, kind: room, deck: 5, polygon: [[-83.65, 5.35], [-0.35, 5.35], [-0.35, 9.25], [-83.65, 9.25]]}
    - {name: cabins-5-outp+0, kind: room, deck: 5, polygon: [[0.35, 5.35], [83.65, 5.35], [83.65, 9.25], [0.35, 9.25]]}
    - {name: cabins-5-inp-82, kind: room, deck: 5, polygon: [[-81.85000000000001, 0.44999999999999996], [-67.55, 0.44999999999999996], [-67.55, 2.4499999999999997], [-81.85000000000001, 2.4499999999999997]]}
    - {name: cabins-5-inp-60, kind: room, deck: 5, polygon: [[-59.449999999999996, 0.44999999999999996], [-27.15, 0.44999999999999996], [-27.15, 2.4499999999999997], [-59.449999999999996, 2.4499999999999997]]}
    - {name: cabins-5-inp-18, kind: room, deck: 5, polygon: [[-17.45, 0.44999999999999996], [-3.150000000000001, 0.44999999999999996], [-3.150000000000001, 2.4499999999999997], [-17.45, 2.4499999999999997]]}
    - {name: cabins-5-inp+0, kind: room, deck: 5, polygon: [[0.35, 0.44999999999999996], [14.65, 0.44999999999999996], [14.65, 2.4499999999999997], [0.35, 2.4499999999999997]]}
    - {name: cabins-5-inp+24, kind: room, deck: 5, polygon: [[24.55, 0.44999999999999996], [56.85, 0.44999999999999996], [56.85, 2.4499999999999997], [24.55, 2.4499999999999997]]}
    - {name: cabins-5-inp+66, kind: room, deck: 5, polygon: [[66.55, 0.44999999999999996], [80.85000000000001, 0.44999999999999996], [80.85000000000001, 2.4499999999999997], [66.55, 2.4499999999999997]]}
    - {name: cabins-5-outs-84, kind: room, deck: 5, polygon: [[-83.65, -9.25], [-0.35, -9.25], [-0.35, -5.35], [-83.65, -5.35]]}
    - {name: cabins-5-outs+0, kind: room, deck: 5, polygon: [[0.35, -9.25], [83.65, -9.25], [83.65, -5.35], [0.35, -5.35]]}
    - {name: cabins-5-ins-82, kind: room, deck: 5, polygon: [[-81.85000000000001, -2.4499999999999997], [-67.55, -2.4499999999999997], [-67.55, -0.44999999999999996], [-81.85000000000001, -0.44999999999999996]]}
    - {name: cabins-5-ins-60, kind: room, deck: 5, polygon: [[-59.449999999999996, -2.4499999999999997], [-27.15, -2.4499999999999997], [-27.15, -0.44999999999999996], [-59.449999999999996, -0.44999999999999996]]}
    - {name: cabins-5-ins-18, kind: room, deck: 5, polygon: [[-17.45, -2.4499999999999997], [-3.150000000000001, -2.4499999999999997], [-3.150000000000001, -0.44999999999999996], [-17.45, -0.44999999999999996]]}
    - {name: cabins-5-ins+0, kind: room, deck: 5, polygon: [[0.35, -2.4499999999999997], [14.65, -2.4499999999999997], [14.65, -0.44999999999999996], [0.35, -0.44999999999999996]]}
    - {name: cabins-5-ins+24, kind: room, deck: 5, polygon: [[24.55, -2.4499999999999997], [56.85, -2.4499999999999997], [56.85, -0.44999999999999996], [24.55, -0.44999999999999996]]}
    - {name: cabins-5-ins+66, kind: room, deck: 5, polygon: [[66.55, -2.4499999999999997], [80.85000000000001, -2.4499999999999997], [80.85000000000001, -0.44999999999999996], [66.55, -0.44999999999999996]]}
    - {name: cabins-6-outp-84, kind: room, deck: 6, polygon: [[-83.65, 5.35], [-0.35, 5.35], [-0.35, 9.25], [-83.65, 9.25]]}
    - {name: cabins-6-outp+0, kind: room, deck: 6, polygon: [[0.35, 5.35], [83.65, 5.35], [83.65, 9.25], [0.35, 9.25]]}
    - {name: cabins-6-inp-82, kind: room, deck: 6, polygon: [[-81.85000000000001, 0.44999999999999996], [-67.55, 0.44999999999999996], [-67.55, 2.4499999999999997], [-81.85000000000001, 2.4499999999999997]]}
    - {name: cabins-6-inp-60, kind: room, deck: 6, polygon: [[-59.449999999999996, 0.44999999999999996], [-27.15, 0.44999999999999996], [-27.15, 2.4499999999999997], [-59.449999999999996, 2.4499999999999997]]}
    - {name: cabins-6-inp-18, kind: room, deck: 6, polygon: [[-17.45, 0.44999999999999996], [-3.150000000000001, 0.44999999999999996], [-3.150000000000001, 2.4499999999999997], [-17.45, 2.4499999999999997]]}
    - {name: cabins-6-inp+0, kind: room, deck: 6, polygon: [[0.35, 0.44999999999999996], [14.65, 0.44999999999999996], [14.65, 2.4499999999999997], [0.35, 2.4499999999999997]]}
    - {name: cabins-6-inp+24, kind: room, deck: 6, polygon: [[24.55, 0.44999999999999996], [56.85, 0.44999999999999996], [56.85, 2.4499999999999997], [24.55, 2.4499999999999997]]}
    - {name: cabins-6-inp+66, kind: room, deck: 6, polygon: [[66.55, 0.44999999999999996], [80.85000000000001, 0.44999999999999996], [80.85000000000001, 2.4499999999999997], [66.55, 2.4499999999999997]]}
    - {name: cabins-6-outs-84, kind: room, deck: 6, polygon: [[-83.65, -9.25], [-0.35, -9.25], [-0.35, -5.35], [-83.65, -5.35]]}
    - {name: cabins-6-outs+0, kind: room, deck: 6, polygon: [[0.35, -9.25], [83.65, -9.25], [83.65, -5.35], [0.35, -5.35]]}
    - {name: cabins-6-ins-82, kind: room, deck: 6, polygon: [[-81.85000000000001, -2.4499999999999997], [-67.55, -2.4499999999999997], [-67.55, -0.44999999999999996], [-81.85000000000001, -0.44999999999999996]]}
    - {name: cabins-6-ins-60, kind: room, deck: 6, polygon: [[-59.449999999999996, -2.4499999999999997], [-27.15, -2.4499999999999997], [-27.15, -0.44999999999999996], [-59.449999999999996, -0.44999999999999996]]}
    - {name: cabins-6-ins-18, kind: room, deck: 6, polygon: [[-17.45, -2.4499999999999997], [-3.150000000000001, -2.4499999999999997], [-3.150000000000001, -0.44999999999999996], [-17.45, -0.44999999999999996]]}
    - {name: cabins-6-ins+0, kind: room, deck: 6, polygon: [[0.35, -2.4499999999999997], [14.65, -2.4499999999999997], [14.65, -0.44999999999999996], [0.35, -0.44999999999999996]]}
    - {name: cabins-6-ins+24, kind: room, deck: 6, polygon: [[24.55, -2.4499999999999997], [56.85, -2.4499999999999997], [56.85, -0.44999999999999996], [24.55, -0.44999999999999996]]}
    - {name: cabins-6-ins+66, kind: room, deck: 6, polygon: [[66.55, -2.4499999999999997], [80.85000000000001, -2.4499999999999997], [80.85000000000001, -0.44999999999999996], [66.55, -0.44999999999999996]]}
    - {name: cabins-8-outp-84, kind: room, deck: 8, polygon: [[-83.65, 5.35], [-0.35, 5.35], [-0.35, 9.25], [-83.65, 9.25]]}
    - {name: cabins-8-outp+0, kind: room, deck: 8, polygon: [[0.35, 5.35], [83.65, 5.35], [83.65, 9.25], [0.35, 9.25]]}
    - {name: cabins-8-inp-82, kind: room, deck: 8, polygon: [[-81.85000000000001, 0.44999999999999996], [-67.55, 0.44999999999999996], [-67.55, 2.4499999999999997], [-81.85000000000001, 2.4499999999999997]]}
    - {name: cabins-8-inp-60, kind: room, deck: 8, polygon: [[-59.449999999999996, 0.44999999999999996], [-27.15, 0.44999999999999996], [-27.15, 2.4499999999999997], [-59.449999999999996, 2.4499999999999997]]}
    - {name: cabins-8-inp-18, kind: room, deck: 8, polygon: [[-17.45, 0.44999999999999996], [-3.150000000000001, 0.44999999999999996], [-3.150000000000001, 2.4499999999999997], [-17.45, 2.4499999999999997]]}
    - {name: cabins-8-inp+0, kind: room, deck: 8, polygon: [[0.35, 0.44999999999999996], [14.65, 0.44999999999999996], [14.65, 2.4499999999999997], [0.35, 2.4499999999999997]]}
    - {name: cabins-8-inp+24, kind: room, deck: 8, polygon: [[24.55, 0.44999999999999996], [56.85, 0.44999999999999996], [56.85, 2.4499999999999997], [24.55, 2.4499999999999997]]}
    - {name: cabins-8-inp+66, kind: room, deck: 8, polygon: [[66.55, 0.44999999999999996], [80.85000000000001, 0.44999999999999996], [80.85000000000001, 2.4499999999999997], [66.55, 2.4499999999999997]]}
    - {name: cabins-8-outs-84, kind: room, deck: 8, polygon: [[-83.65, -9.25], [-0.35, -9.25], [-0.35, -5.35], [-83.65, -5.35]]}
    - {name: cabins-8-outs+0, kind: room, deck: 8, polygon: [[0.35, -9.25], [83.65, -9.25], [83.65, -5.35], [0.35, -5.35]]}
    - {name: cabins-8-ins-82, kind: room, deck: 8, polygon: [[-81.85000000000001, -2.4499999999999997], [-67.55, -2.4499999999999997], [-67.55, -0.44999999999999996], [-81.85000000000001, -0.44999999999999996]]}
    - {name: cabins-8-ins-60, kind: room, deck: 8, polygon: [[-59.449999999999996, -2.4499999999999997], [-27.15, -2.4499999999999997], [-27.15, -0.44999999999999996], [-59.449999999999996, -0.44999999999999996]]}
    - {name: cabins-8-ins-18, kind: room, deck: 8, polygon: [[-17.45, -2.4499999999999997], [-3.150000000000001, -2.4499999999999997], [-3.150000000000001, -0.44999999999999996], [-17.45, -0.44999999999999996]]}
    - {name: cabins-8-ins+0, kind: room, deck: 8, polygon: [[0.35, -2.4499999999999997], [14.65, -2.4499999999999997], [14.65, -0.44999999999999996], [0.35, -0.44999999999999996]]}
    - {name: cabins-8-ins+24, kind: room, deck: 8, polygon: [[24.55, -2.4499999999999997], [56.85, -2.4499999999999997], [56.85, -0.44999999999999996], [24.55, -0.44999999999999996]]}
    - {name: cabins-8-ins+66, kind: room, deck: 8, polygon: [[66.55, -2.4499999999999997], [80.85000000000001, -2.4499999999999997], [80.85000000000001, -0.44999999999999996], [66.55, -0.44999999999999996]]}
  doors:
    - {name: restaurant-main-exit, deck: 7, min: [-60.0, -1.5], max: [-59.8, 1.5], open: true}
  stairs:
    - {name: A-5-6, lower: {deck: 5, at: [-65.2, 0.0]}, upper: {deck: 6, at: [-60.8, 0.0]}, length: 5.2, width: 1.6}
    - {name: A-6-7, lower: {deck: 6, at: [-65.2, 0.0]}, upper: {deck: 7, at: [-60.8, 0.0]}, length: 5.2, width: 1.6}
    - {name: A-7-8, lower: {deck: 7, at: [-65.2, 0.0]}, upper: {deck: 8, at: [-60.8, 0.0]}, length: 5.2, width: 1.6}
    - {name: B-5-6, lower: {deck: 5, at: [-23.2, 0.0]}, upper: {deck: 6, at: [-18.8, 0.0]}, length: 5.2, width: 1.6}
    - {name: B-6-7, lower: {deck: 6, at: [-23.2, 0.0]}, upper: {deck: 7, at: [-18.8, 0.0]}, length: 5.2, width: 1.6}
    - {name: B-7-8, lower: {deck: 7, at: [-23.2, 0.0]}, upper: {deck: 8, at: [-18.8, 0.0]}, length: 5.2, width: 1.6}
    - {name: C-5-6, lower: {deck: 5, at: [18.8, 0.0]}, upper: {deck: 6, at: [23.2, 0.0]}, length: 5.2, width: 1.6}
    - {name: C-6-7, lower: {deck: 6, at: [18.8, 0.0]}, upper: {deck: 7, at: [23.2, 0.0]}, length: 5.2, width: 1.6}
    - {name: C-7-8, lower: {deck: 7, at: [18.8, 0.0]}, upper: {deck: 8, at: [23.2, 0.0]}, length: 5.2, width: 1.6}
    - {name: D-5-6, lower: {deck: 5, at: [60.8, 0.0]}, upper: {deck: 6, at: [65.2, 0.0]}, length: 5.2, width: 1.6}
    - {name: D-6-7, lower: {deck: 6, at: [60.8, 0.0]}, upper: {deck: 7, at: [65.2, 0.0]}, length: 5.2, width: 1.6}
    - {name: D-7-8, lower: {deck: 7, at: [60.8, 0.0]}, upper: {deck: 8, at: [65.2, 0.0]}, length: 5.2, width: 1.6}

demographics: ../data/imo-msc1533-population.yaml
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
      - {kind: collision_avoidance, weight: 2.0, radius: 0.8, distance: 4.0}
      - {kind: inclination, weight: 1.0}

populations:
  - {name: cabins-5-outp-84, count: 95, start: cabins-5-outp-84, target: aft-station, response: {distribution: night}}
  - {name: cabins-5-outp+0, count: 95, start: cabins-5-outp+0, target: fwd-station, response: {distribution: night}}
  - {name: cabins-5-inp-82, count: 17, start: cabins-5-inp-82, target: aft-station, response: {distribution: night}}
  - {name: cabins-5-inp-60, count: 38, start: cabins-5-inp-60, target: aft-station, response: {distribution: night}}
  - {name: cabins-5-inp-18, count: 17, start: cabins-5-inp-18, target: aft-station, response: {distribution: night}}
  - {name: cabins-5-inp+0, count: 17, start: cabins-5-inp+0, target: fwd-station, response: {distribution: night}}
  - {name: cabins-5-inp+24, count: 38, start: cabins-5-inp+24, target: fwd-station, response: {distribution: night}}
  - {name: cabins-5-inp+66, count: 17, start: cabins-5-inp+66, target: fwd-station, response: {distribution: night}}
  - {name: cabins-5-outs-84, count: 95, start: cabins-5-outs-84, target: aft-station, response: {distribution: night}}
  - {name: cabins-5-outs+0, count: 95, start: cabins-5-outs+0, target: fwd-station, response: {distribution: night}}
  - {name: cabins-5-ins-82, count: 17, start: cabins-5-ins-82, target: aft-station, response: {distribution: night}}
  - {name: cabins-5-ins-60, count: 38, start: cabins-5-ins-60, target: aft-station, response: {distribution: night}}
  - {name: cabins-5-ins-18, count: 17, start: cabins-5-ins-18, target: aft-station, response: {distribution: night}}
  - {name: cabins-5-ins+0, count: 17, start: cabins-5-ins+0, target: fwd-station, response: {distribution: night}}
  - {name: cabins-5-ins+24, count: 38, start: cabins-5-ins+24, target: fwd-station, response: {distribution: night}}
  - {name: cabins-5-ins+66, count: 17, start: cabins-5-ins+66, target: fwd-station, response: {distribution: night}}
  - {name: cabins-6-outp-84, count: 95, start: cabins-6-outp-84, target: aft-station, response: {distribution: night}}
  - {name: cabins-6-outp+0, count: 95, start: cabins-6-outp+0, target: fwd-station, response: {distribution: night}}
  - {name: cabins-6-inp-82, count: 17, start: cabins-6-inp-82, target: aft-station, response: {distribution: night}}
  - {name: cabins-6-inp-60, count: 38, start: cabins-6-inp-60, target: aft-station, response: {distribution: night}}
  - {name: cabins-6-inp-18, count: 17, start: cabins-6-inp-18, target: aft-station, response: {distribution: night}}
  - {name: cabins-6-inp+0, count: 17, start: cabins-6-inp+0, target: fwd-station, response: {distribution: night}}
  - {name: cabins-6-inp+24, count: 38, start: cabins-6-inp+24, target: fwd-station, response: {distribution: night}}
  - {name: cabins-6-inp+66, count: 17, start: cabins-6-inp+66, target: fwd-station, response: {distribution: night}}
  - {name: cabins-6-outs-84, count: 95, start: cabins-6-outs-84, target: aft-station, response: {distribution: night}}
  - {name: cabins-6-outs+0, count: 95, start: cabins-6-outs+0, target: fwd-station, response: {distribution: night}}
  - {name: cabins-6-ins-82, count: 17, start: cabins-6-ins-82, target: aft-station, response: {distribution: night}}
  - {name: cabins-6-ins-60, count: 38, start: cabins-6-ins-60, target: aft-station, response: {distribution: night}}
  - {name: cabins-6-ins-18, count: 17, start: cabins-6-ins-18, target: aft-station, response: {distribution: night}}
  - {name: cabins-6-ins+0, count: 17, start: cabins-6-ins+0, target: fwd-station, response: {distribution: night}}
  - {name: cabins-6-ins+24, count: 38, start: cabins-6-ins+24, target: fwd-station, response: {distribution: night}}
  - {name: cabins-6-ins+66, count: 17, start: cabins-6-ins+66, target: fwd-station, response: {distribution: night}}
  - {name: cabins-8-outp-84, count: 94, start: cabins-8-outp-84, target: aft-station, response: {distribution: night}}
  - {name: cabins-8-inp-82, count: 16, start: cabins-8-inp-82, target: aft-station, response: {distribution: night}}
  - {name: cabins-8-inp-60, count: 37, start: cabins-8-inp-60, target: aft-station, response: {distribution: night}}
  - {name: cabins-8-inp-18, count: 16, start: cabins-8-inp-18, target: aft-station, response: {distribution: night}}
  - {name: cabins-8-inp+0, count: 16, start: cabins-8-inp+0, target: fwd-station, response: {distribution: night}}
  - {name: cabins-8-inp+24, count: 37, start: cabins-8-inp+24, target: fwd-station, response: {distribution: night}}
  - {name: cabins-8-inp+66, count: 16, start: cabins-8-inp+66, target: fwd-station, response: {distribution: night}}
  - {name: cabins-8-outs-84, count: 94, start: cabins-8-outs-84, target: aft-station, response: {distribution: night}}
  - {name: cabins-8-ins-82, count: 16, start: cabins-8-ins-82, target: aft-station, response: {distribution: night}}
  - {name: cabins-8-ins-60, count: 37, start: cabins-8-ins-60, target: aft-station, response: {distribution: night}}
  - {name: cabins-8-ins-18, count: 16, start: cabins-8-ins-18, target: aft-station, response: {distribution: night}}
  - {name: cabins-8-ins+0, count: 16, start: cabins-8-ins+0, target: fwd-station, response: {distribution: night}}
  - {name: cabins-8-ins+24, count: 37, start: cabins-8-ins+24, target: fwd-station, response: {distribution: night}}
  - {name: cabins-8-ins+66, count: 16, start: cabins-8-ins+66, target: fwd-station, response: {distribution: night}}
  - {name: crew-cabins-8-outp+0, count: 0, crew: 67, start: cabins-8-outp+0, target: fwd-station, response: {distribution: night}}
  - {name: crew-cabins-8-outs+0, count: 0, crew: 66, start: cabins-8-outs+0, target: fwd-station, response: {distribution: night}}
  - {name: crew-galley, count: 0, crew: 67, start: galley, target: fwd-station, response: {distribution: night}}

ship_motion:
  source: none

cases:
  case1-night: {}
  case2-day:
    populations:
      - {name: cabins-5-outp-84, count: 24, start: cabins-5-outp-84, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-outp+0, count: 24, start: cabins-5-outp+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-inp-82, count: 5, start: cabins-5-inp-82, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-inp-60, count: 10, start: cabins-5-inp-60, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-inp-18, count: 5, start: cabins-5-inp-18, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-inp+0, count: 5, start: cabins-5-inp+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-inp+24, count: 10, start: cabins-5-inp+24, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-inp+66, count: 5, start: cabins-5-inp+66, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-outs-84, count: 24, start: cabins-5-outs-84, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-outs+0, count: 24, start: cabins-5-outs+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-ins-82, count: 5, start: cabins-5-ins-82, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-ins-60, count: 10, start: cabins-5-ins-60, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-ins-18, count: 5, start: cabins-5-ins-18, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-ins+0, count: 5, start: cabins-5-ins+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-ins+24, count: 10, start: cabins-5-ins+24, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-ins+66, count: 5, start: cabins-5-ins+66, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-outp-84, count: 23, start: cabins-6-outp-84, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-outp+0, count: 23, start: cabins-6-outp+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-inp-82, count: 4, start: cabins-6-inp-82, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-inp-60, count: 9, start: cabins-6-inp-60, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-inp-18, count: 4, start: cabins-6-inp-18, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-inp+0, count: 4, start: cabins-6-inp+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-inp+24, count: 9, start: cabins-6-inp+24, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-inp+66, count: 4, start: cabins-6-inp+66, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-outs-84, count: 23, start: cabins-6-outs-84, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-outs+0, count: 23, start: cabins-6-outs+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-ins-82, count: 4, start: cabins-6-ins-82, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-ins-60, count: 9, start: cabins-6-ins-60, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-ins-18, count: 4, start: cabins-6-ins-18, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-ins+0, count: 4, start: cabins-6-ins+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-ins+24, count: 9, start: cabins-6-ins+24, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-ins+66, count: 4, start: cabins-6-ins+66, target: fwd-station, response: {distribution: day}}
      - {name: cabins-8-outp-84, count: 23, start: cabins-8-outp-84, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-inp-82, count: 4, start: cabins-8-inp-82, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-inp-60, count: 9, start: cabins-8-inp-60, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-inp-18, count: 4, start: cabins-8-inp-18, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-inp+0, count: 4, start: cabins-8-inp+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-8-inp+24, count: 9, start: cabins-8-inp+24, target: fwd-station, response: {distribution: day}}
      - {name: cabins-8-inp+66, count: 4, start: cabins-8-inp+66, target: fwd-station, response: {distribution: day}}
      - {name: cabins-8-outs-84, count: 23, start: cabins-8-outs-84, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-ins-82, count: 4, start: cabins-8-ins-82, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-ins-60, count: 9, start: cabins-8-ins-60, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-ins-18, count: 4, start: cabins-8-ins-18, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-ins+0, count: 4, start: cabins-8-ins+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-8-ins+24, count: 9, start: cabins-8-ins+24, target: fwd-station, response: {distribution: day}}
      - {name: cabins-8-ins+66, count: 4, start: cabins-8-ins+66, target: fwd-station, response: {distribution: day}}
      - {name: restaurant, count: 500, start: restaurant, target: aft-station, response: {distribution: day}}
      - {name: atrium-aft, count: 175, start: atrium-aft, target: aft-station, response: {distribution: day}}
      - {name: atrium-fwd, count: 175, start: atrium-fwd, target: fwd-station, response: {distribution: day}}
      - {name: lounge, count: 500, start: lounge, target: fwd-station, response: {distribution: day}}
      - {name: crew-cabins-8-outp+0, count: 0, crew: 33, start: cabins-8-outp+0, target: fwd-station, response: {distribution: day}}
      - {name: crew-cabins-8-outs+0, count: 0, crew: 33, start: cabins-8-outs+0, target: fwd-station, response: {distribution: day}}
      - {name: crew-galley, count: 0, crew: 134, start: galley, target: fwd-station, response: {distribution: day}}
  case3-night-stair-B-out:
    topology:
      stairs:
        - {name: A-5-6, lower: {deck: 5, at: [-65.2, 0.0]}, upper: {deck: 6, at: [-60.8, 0.0]}, length: 5.2, width: 1.6}
        - {name: A-6-7, lower: {deck: 6, at: [-65.2, 0.0]}, upper: {deck: 7, at: [-60.8, 0.0]}, length: 5.2, width: 1.6}
        - {name: A-7-8, lower: {deck: 7, at: [-65.2, 0.0]}, upper: {deck: 8, at: [-60.8, 0.0]}, length: 5.2, width: 1.6}
        - {name: C-5-6, lower: {deck: 5, at: [18.8, 0.0]}, upper: {deck: 6, at: [23.2, 0.0]}, length: 5.2, width: 1.6}
        - {name: C-6-7, lower: {deck: 6, at: [18.8, 0.0]}, upper: {deck: 7, at: [23.2, 0.0]}, length: 5.2, width: 1.6}
        - {name: C-7-8, lower: {deck: 7, at: [18.8, 0.0]}, upper: {deck: 8, at: [23.2, 0.0]}, length: 5.2, width: 1.6}
        - {name: D-5-6, lower: {deck: 5, at: [60.8, 0.0]}, upper: {deck: 6, at: [65.2, 0.0]}, length: 5.2, width: 1.6}
        - {name: D-6-7, lower: {deck: 6, at: [60.8, 0.0]}, upper: {deck: 7, at: [65.2, 0.0]}, length: 5.2, width: 1.6}
        - {name: D-7-8, lower: {deck: 7, at: [60.8, 0.0]}, upper: {deck: 8, at: [65.2, 0.0]}, length: 5.2, width: 1.6}
  case4-day-restaurant-exit-closed:
    topology:
      doors:
        - {name: restaurant-main-exit, deck: 7, min: [-60.0, -1.5], max: [-59.8, 1.5], open: false}
    populations:
      - {name: cabins-5-outp-84, count: 24, start: cabins-5-outp-84, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-outp+0, count: 24, start: cabins-5-outp+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-inp-82, count: 5, start: cabins-5-inp-82, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-inp-60, count: 10, start: cabins-5-inp-60, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-inp-18, count: 5, start: cabins-5-inp-18, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-inp+0, count: 5, start: cabins-5-inp+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-inp+24, count: 10, start: cabins-5-inp+24, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-inp+66, count: 5, start: cabins-5-inp+66, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-outs-84, count: 24, start: cabins-5-outs-84, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-outs+0, count: 24, start: cabins-5-outs+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-ins-82, count: 5, start: cabins-5-ins-82, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-ins-60, count: 10, start: cabins-5-ins-60, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-ins-18, count: 5, start: cabins-5-ins-18, target: aft-station, response: {distribution: day}}
      - {name: cabins-5-ins+0, count: 5, start: cabins-5-ins+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-ins+24, count: 10, start: cabins-5-ins+24, target: fwd-station, response: {distribution: day}}
      - {name: cabins-5-ins+66, count: 5, start: cabins-5-ins+66, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-outp-84, count: 23, start: cabins-6-outp-84, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-outp+0, count: 23, start: cabins-6-outp+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-inp-82, count: 4, start: cabins-6-inp-82, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-inp-60, count: 9, start: cabins-6-inp-60, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-inp-18, count: 4, start: cabins-6-inp-18, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-inp+0, count: 4, start: cabins-6-inp+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-inp+24, count: 9, start: cabins-6-inp+24, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-inp+66, count: 4, start: cabins-6-inp+66, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-outs-84, count: 23, start: cabins-6-outs-84, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-outs+0, count: 23, start: cabins-6-outs+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-ins-82, count: 4, start: cabins-6-ins-82, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-ins-60, count: 9, start: cabins-6-ins-60, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-ins-18, count: 4, start: cabins-6-ins-18, target: aft-station, response: {distribution: day}}
      - {name: cabins-6-ins+0, count: 4, start: cabins-6-ins+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-ins+24, count: 9, start: cabins-6-ins+24, target: fwd-station, response: {distribution: day}}
      - {name: cabins-6-ins+66, count: 4, start: cabins-6-ins+66, target: fwd-station, response: {distribution: day}}
      - {name: cabins-8-outp-84, count: 23, start: cabins-8-outp-84, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-inp-82, count: 4, start: cabins-8-inp-82, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-inp-60, count: 9, start: cabins-8-inp-60, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-inp-18, count: 4, start: cabins-8-inp-18, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-inp+0, count: 4, start: cabins-8-inp+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-8-inp+24, count: 9, start: cabins-8-inp+24, target: fwd-station, response: {distribution: day}}
      - {name: cabins-8-inp+66, count: 4, start: cabins-8-inp+66, target: fwd-station, response: {distribution: day}}
      - {name: cabins-8-outs-84, count: 23, start: cabins-8-outs-84, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-ins-82, count: 4, start: cabins-8-ins-82, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-ins-60, count: 9, start: cabins-8-ins-60, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-ins-18, count: 4, start: cabins-8-ins-18, target: aft-station, response: {distribution: day}}
      - {name: cabins-8-ins+0, count: 4, start: cabins-8-ins+0, target: fwd-station, response: {distribution: day}}
      - {name: cabins-8-ins+24, count: 9, start: cabins-8-ins+24, target: fwd-station, response: {distribution: day}}
      - {name: cabins-8-ins+66, count: 4, start: cabins-8-ins+66, target: fwd-station, response: {distribution: day}}
      - {name: restaurant, count: 500, start: restaurant, target: aft-station, response: {distribution: day}}
      - {name: atrium-aft, count: 175, start: atrium-aft, target: aft-station, response: {distribution: day}}
      - {name: atrium-fwd, count: 175, start: atrium-fwd, target: fwd-station, response: {distribution: day}}
      - {name: lounge, count: 500, start: lounge, target: fwd-station, response: {distribution: day}}
      - {name: crew-cabins-8-outp+0, count: 0, crew: 33, start: cabins-8-outp+0, target: fwd-station, response: {distribution: day}}
      - {name: crew-cabins-8-outs+0, count: 0, crew: 33, start: cabins-8-outs+0, target: fwd-station, response: {distribution: day}}
      - {name: crew-galley, count: 0, crew: 134, start: galley, target: fwd-station, response: {distribution: day}}
