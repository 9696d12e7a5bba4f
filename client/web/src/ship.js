// The ship's motion on its group: roll about x, then pitch about y (the capture's order,
// R = Ry(pitch) Rx(roll)); the sea stays where it is, so the deck is seen to heel.

export function applyShipMotion(shipGroup, ship) {
  const [roll, pitch] = Array.isArray(ship?.rotation) ? ship.rotation : [0, 0];
  shipGroup.rotation.set(Number(roll) || 0, Number(pitch) || 0, 0, 'ZYX');
  shipGroup.updateMatrixWorld(true);
}
