# Invitations for the browser page of this session (velos-gateway --invites; docs/web-client.md).
# EXAMPLE TOKENS, for a gateway listening on this machine only (its default, 127.0.0.1). For
# anyone else, make your own: one per person, e.g. `openssl rand -hex 16`, and keep the file private.
invites:
  - {token: example-designer-token-0001, name: Designer, role: designer}
  - {token: example-crew-token-000000002, name: Bosun, role: crew}
  - {token: example-passenger-token-003, name: Passenger, role: passenger}
  - {token: example-observer-token-0004, name: Observer, role: observer}
