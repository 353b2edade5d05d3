# placeholder, filled next
