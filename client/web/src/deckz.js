// Heights of decks: by id (doors, areas name decks by id) and by index (frames carry the index).

export function deckZById(scene, id) {
  const d = scene.decks?.find((deck) => deck.id === id);
  return d ? d.z : (scene.decks?.[0]?.z ?? 0);
}

export function deckZByIndex(scene, index) {
  return scene.decks?.[index]?.z ?? scene.decks?.[0]?.z ?? 0;
}
