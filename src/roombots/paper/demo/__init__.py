"""paper.demo."""
