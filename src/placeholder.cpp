namespace vtol {}
