# thermal: issue 4
