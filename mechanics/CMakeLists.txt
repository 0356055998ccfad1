# mechanics: issue 3
