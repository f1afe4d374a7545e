# surfaces tests
