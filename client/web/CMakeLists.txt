# The browser page, bundled from client/web/src by esbuild (node_modules from npm ci, tools/install-deps.sh).
# (placeholder: the page's build is being written)
