# Browser tests: real velos-server, velos-gateway and headless Chromium (puppeteer-core).
# (placeholder: the tests are being written)
