// Heights of decks: by id (doors, areas name decks by id) and by index (frames carry the index).

export function deckZById(scene, id) {
  const d = scene.decks?.find((deck) => deck.id === id);
  return d ? d.z : (scene.decks?.[0]?.z ?? 0);
}

export function deckZByIndex(scene, index) {
  return scene.decks?.[index]?.z ?? scene.decks?.[0]?.z ?? 0;
}

/// The id of the deck a point at height `z` stands on: the highest deck not above it (with a
/// little slack for the floor's own thickness), else the lowest.
export function deckIdAt(scene, z) {
  const decks = [...(scene.decks ?? [])].sort((a, b) => a.z - b.z);
  let on = decks[0];
  for (const d of decks) if (d.z <= z + 0.3) on = d;
  return on?.id;
}
