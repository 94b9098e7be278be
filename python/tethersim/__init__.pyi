# placeholder, replaced by the stub
