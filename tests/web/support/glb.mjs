// Reads the triangles of the gateway's decks.glb (one mesh, POSITION and COLOR_0 as float VEC3,
// not indexed): enough for a test to find a patch of plain floor.

export function readGlbTriangles(bytes) {
  if (bytes.readUInt32LE(0) !== 0x46546c67) throw new Error('not a binary glTF');
  const jsonLength = bytes.readUInt32LE(12);
  const doc = JSON.parse(bytes.toString('utf8', 20, 20 + jsonLength));
  const binStart = 20 + jsonLength + 8;
  const primitive = doc.meshes[0].primitives[0];
  const column = (accessorIndex) => {
    const a = doc.accessors[accessorIndex];
    const view = doc.bufferViews[a.bufferView];
    const offset = binStart + (view.byteOffset ?? 0) + (a.byteOffset ?? 0);
    return Array.from({ length: a.count }, (_, i) => [0, 1, 2].map((k) => bytes.readFloatLE(offset + (i * 3 + k) * 4)));
  };
  if (primitive.indices !== undefined) throw new Error('indexed glTF: not read here');
  const positions = column(primitive.attributes.POSITION);
  const colours = column(primitive.attributes.COLOR_0);
  const triangles = [];
  for (let i = 0; i + 2 < positions.length; i += 3)
    triangles.push({ points: [positions[i], positions[i + 1], positions[i + 2]], colour: colours[i] });
  return triangles;
}
