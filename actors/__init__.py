"""The Pykka actors of the robot's mind and the `apprentice` command that starts them."""
