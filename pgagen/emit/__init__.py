"""Emit stage: printers per language, library -> template context, manifest, files."""
