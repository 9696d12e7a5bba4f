// The page's one WebSocket to the gateway: JSON messages and binary frames in, JSON out.
// No reconnect: a closed connection stays closed, with its code and reason shown.

export function webSocketUrl(token) {
  const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
  return `${scheme}//${location.host}/ws?token=${encodeURIComponent(token)}`;
}

/// handlers: onOpen(), onMessage(obj), onFrame(ArrayBuffer), onClose(code, reason), onBadText(text)
export function connect(url, handlers) {
  const socket = new WebSocket(url);
  socket.binaryType = 'arraybuffer';
  socket.addEventListener('open', () => handlers.onOpen?.());
  socket.addEventListener('message', (e) => {
    if (e.data instanceof ArrayBuffer) {
      handlers.onFrame?.(e.data);
      return;
    }
    let msg;
    try {
      msg = JSON.parse(e.data);
    } catch {
      handlers.onBadText?.(e.data);
      return;
    }
    handlers.onMessage?.(msg);
  });
  socket.addEventListener('close', (e) => handlers.onClose?.(e.code, e.reason));

  const isOpen = () => socket.readyState === WebSocket.OPEN;
  return {
    send(obj) {
      if (isOpen()) socket.send(JSON.stringify(obj));
    },
    sendRaw(data) {
      if (isOpen()) socket.send(data);
    },
    isOpen,
    close: () => socket.close(),
  };
}
