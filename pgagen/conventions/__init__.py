"""Identity checks across dimensions and profiles, profile comparison."""
