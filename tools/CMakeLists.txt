# tools: filled in below
