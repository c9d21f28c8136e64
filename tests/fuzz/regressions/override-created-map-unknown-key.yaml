rig: x
#set foo.bar=1
