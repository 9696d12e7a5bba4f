// The gateway's HTTP side: the scene as JSON and the still geometry as glTF, both behind the token.

export function apiUrl(path, token) {
  return `/api/${path}?token=${encodeURIComponent(token)}`;
}

/// The scene (docs/web-protocol.md, /api/scene); throws an Error carrying the HTTP status.
export async function fetchScene(token) {
  const response = await fetch(apiUrl('scene', token));
  if (!response.ok) {
    const error = new Error(`/api/scene: HTTP ${response.status} ${response.statusText}`);
    error.status = response.status;
    throw error;
  }
  return response.json();
}
